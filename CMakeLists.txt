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
