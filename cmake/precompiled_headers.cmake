# Precompiled headers: the heavy library headers (nlohmann-json in nearly every file of the harness,
# CLI11 in the commands, GoogleTest and RapidCheck in the tests) are parsed once per target instead
# of once per source file, about 40% of a file's compile time at -O2. Only system headers go in, so
# the layering (each layer sees its own headers and those of the layers it links) is unchanged.
# -DROCKSPH_PCH=OFF builds without them, e.g. to check that every file includes what it uses.
option(ROCKSPH_PCH "Precompile the heavy library headers per target" ON)

set(ROCKSPH_PCH_STD <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional> <sstream>
    <stdexcept> <string> <string_view> <vector>)

function(rocksph_precompile_headers target)
  if(ROCKSPH_PCH)
    target_precompile_headers(${target} PRIVATE ${ROCKSPH_PCH_STD} ${ARGN})
  endif()
endfunction()
