cmake_minimum_required(VERSION 3.25)
project(rocksph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Bit-identical results need the same rounding everywhere: no contraction into FMAs, no fast-math.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(ROCKSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKSPH_MPI "Build the MPI ensemble driver (OpenMPI)" OFF)
option(ROCKSPH_TESTS "Build the test suite" ON)
option(ROCKSPH_BENCH "Build the Google Benchmark target" ON)
option(ROCKSPH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; every library instrumented)" OFF)

# ROCKSPH_COMPILE_OPTIONS is the one list of options every target is compiled with; the same list
# is what cmake/provenance.cmake records as cxx_flags (with CMAKE_CXX_FLAGS, the build type's flags
# and OpenMP's), so the recorded flags are the flags the compiler got.
# -fno-math-errno only drops errno writes from sqrt, and -fno-trapping-math only lets the compiler
# evaluate both sides of a select (so the pair loops vectorise); neither changes a result.
set(ROCKSPH_COMPILE_OPTIONS -ffp-contract=off -fno-fast-math -fno-math-errno -fno-trapping-math -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # clang reports every `omp for simd` loop it leaves scalar (the ghost loops); not a defect.
  list(APPEND ROCKSPH_COMPILE_OPTIONS -Wno-pass-failed)
endif()
if(ROCKSPH_SANITIZE)
  list(APPEND ROCKSPH_COMPILE_OPTIONS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROCKSPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "rocksph: ROCKSPH_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14 (Debian: clang-14 libclang-rt-14-dev)")
  endif()
  # Coverage for libFuzzer in every object; the fuzzer's main() is linked into the targets only.
  list(APPEND ROCKSPH_COMPILE_OPTIONS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
       -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(${ROCKSPH_COMPILE_OPTIONS})
# Under the sanitizers the solver keeps the build's optimisation (its runs are what the sanitized
# tests spend their time in), while the harness, the command line and the tests, which are cold code
# around nlohmann-json and GoogleTest, are compiled at -O0 (the libFuzzer build: -O1, libFuzzer's
# usual level). ASan and UBSan check unoptimised code at least as closely, and it compiles about 3x
# faster than at -O2 with the sanitizers. The one harness file kept at the build's level is
# documents/provenance.cpp, so that the compiler macros every output records are the solver's.
set(ROCKSPH_HARNESS_OPTIMIZATION "")
if(ROCKSPH_FUZZ)
  set(ROCKSPH_HARNESS_OPTIMIZATION -O1)
elseif(ROCKSPH_SANITIZE)
  set(ROCKSPH_HARNESS_OPTIMIZATION -O0)
endif()
function(rocksph_harness_target target)
  if(ROCKSPH_HARNESS_OPTIMIZATION)
    target_compile_options(${target} PRIVATE ${ROCKSPH_HARNESS_OPTIMIZATION})
  endif()
endfunction()

# Unity builds: the harness, the command line and the tests are compiled eight source files to a
# translation unit, so nlohmann-json's, CLI11's and GoogleTest's templates are instantiated and
# compiled once per batch instead of once per file (scripts/test.sh builds four times). The solver
# is not (solver/CMakeLists.txt): its files are compiled one by one, as the goldens were blessed.
# Every file still compiles alone (-DROCKSPH_UNITY=OFF), so names local to a file are unique in
# its folder.
option(ROCKSPH_UNITY "Unity builds of the harness, the command line and the tests" ON)
if(ROCKSPH_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

include(cmake/dependencies.cmake)
include(cmake/provenance.cmake)
include(cmake/precompiled_headers.cmake)

add_subdirectory(solver)
add_subdirectory(verification)
# cmake --install BUILD --prefix P: P/bin/rocksph and the reference data in P/share/rocksph/reference,
# where the installed binary looks for it (verification/documents/reference_dir.hpp).
install(TARGETS rocksph RUNTIME DESTINATION bin)
install(DIRECTORY reference/ DESTINATION share/rocksph/reference)
if(ROCKSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROCKSPH_BENCH)
  add_subdirectory(tests/bench)
endif()
if(ROCKSPH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
