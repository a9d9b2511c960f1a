# libFuzzer targets (ROCKSPH_FUZZ=ON, clang): tests/fuzz/fuzz_NAME.cpp feeds its bytes to the reader the
# command line uses; the seed corpus is corpus/NAME/, the dictionary NAME.dict. Each target is also a
# CTest (label 'fuzz'): a short fixed-time run on the seed corpus that fails on any finding; new inputs go
# to a scratch folder in the build tree, never into the committed corpus. scripts/fuzz.sh runs longer.
set(ROCKSPH_FUZZ_TARGETS drop_batch config result tolerances gate_documents)
set(ROCKSPH_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz target runs as a CTest")
foreach(name ${ROCKSPH_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE rocksph_verification)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  rocksph_harness_target(fuzz_${name})
  # The fixed documents some targets compare against (a small result, its golden, the tolerances).
  target_compile_definitions(fuzz_${name} PRIVATE ROCKSPH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                  ROCKSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz_run.sh $<TARGET_FILE:fuzz_${name}> ${name}
                   ${ROCKSPH_FUZZ_SECONDS} ${CMAKE_BINARY_DIR}/fuzz/ctest)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
