# Compile-time facts every output records: compiler, flags, library versions.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
# The flags every translation unit gets: CMAKE_CXX_FLAGS, the build type's, the language standard,
# the project's ROCKSPH_COMPILE_OPTIONS (the list CMakeLists.txt passes to add_compile_options) and
# OpenMP's. What the compiler made of them is recorded at run time from its predefined macros
# (provenance.compiler_macros).
list(JOIN ROCKSPH_COMPILE_OPTIONS " " _rocksph_options)
set(ROCKSPH_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} ${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION} ${_rocksph_options} ${OpenMP_CXX_FLAGS}")
string(REGEX REPLACE " +" " " ROCKSPH_CXX_FLAGS "${ROCKSPH_CXX_FLAGS}")
string(STRIP "${ROCKSPH_CXX_FLAGS}" ROCKSPH_CXX_FLAGS)
set(ROCKSPH_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
if(ROCKSPH_SANITIZE OR ROCKSPH_FUZZ)
  set(ROCKSPH_SANITIZE_BOOL true)
else()
  set(ROCKSPH_SANITIZE_BOOL false)
endif()
set(ROCKSPH_SOURCE_DIR "${CMAKE_SOURCE_DIR}")
set(ROCKSPH_BINARY_DIR "${CMAKE_BINARY_DIR}")
configure_file(${CMAKE_SOURCE_DIR}/cmake/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/rocksph/build_info.hpp @ONLY)
