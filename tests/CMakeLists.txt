# Unit tests and RapidCheck properties: a namesake NAME_test.cpp per source unit, or a line in
# covered_elsewhere.txt (checked by cli/namesakes.sh), all in one GoogleTest binary.
file(GLOB ROCKSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(rocksph_tests ${ROCKSPH_TEST_SOURCES})
target_link_libraries(rocksph_tests PRIVATE rocksph_verification rapidcheck rapidcheck_gtest GTest::gtest GTest::gtest_main)
target_compile_definitions(rocksph_tests PRIVATE ROCKSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
rocksph_precompile_headers(rocksph_tests <nlohmann/json.hpp> <gtest/gtest.h>)
rocksph_harness_target(rocksph_tests)
include(GoogleTest)
# A fixed RapidCheck seed in CI (docs/developing.md, Property tests: how to replay a counterexample);
# overridable from the environment.
if(DEFINED ENV{RC_PARAMS})
  set(ROCKSPH_RC_PARAMS "$ENV{RC_PARAMS}")
else()
  set(ROCKSPH_RC_PARAMS "seed=20200077 max_success=1000")
endif()
# One environment variable only: gtest_discover_tests flattens PROPERTIES into name-value pairs, so a
# ';'-separated ENVIRONMENT list shifted LABELS out of place and no test had the label 'unit'. The
# tests find the source folder from their compile definition (and provenance from the build's).
if(NOT ROCKSPH_SANITIZE)
  gtest_discover_tests(rocksph_tests DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS unit ENVIRONMENT "RC_PARAMS=${ROCKSPH_RC_PARAMS}")
else()
  # Under the sanitizers a test process costs 0.33 s to start (ASan maps its shadow memory) against
  # 0.02 s, 2 of the sanitized pass's 12 minutes over 400 tests: there the unit tests run as two
  # shards of the one binary (every test, once; a failure names its test in the shard's output).
  foreach(shard 0 1)
    add_test(NAME unit.shard${shard} COMMAND rocksph_tests --gtest_brief=1 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(unit.shard${shard} PROPERTIES LABELS unit COST 300
      ENVIRONMENT "RC_PARAMS=${ROCKSPH_RC_PARAMS};GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard}")
  endforeach()
endif()

# Command-line tests: tests/cli/NAME.sh runs against the built binary (label 'cli'); NAME.LABEL.sh
# gets the label LABEL: 'long' for studies left out of the default suite, 'golden' for the full-run
# golden gate (run in the Release pass of scripts/test.sh, not under the sanitizers).
file(GLOB ROCKSPH_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${ROCKSPH_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set(label cli)
  if(script MATCHES "\\.([a-z]+)\\.sh$")
    set(label ${CMAKE_MATCH_1})
  endif()
  # Exit 77: a part the machine cannot run (no MPI, no gnuplot, no strace) was left out; CTest
  # reports the test as skipped, not passed (tests/cli/common.bash, skip_part).
  set_tests_properties(cli.${name} PROPERTIES LABELS ${label} TIMEOUT 1500 SKIP_RETURN_CODE 77
    ENVIRONMENT "ROCKSPH=$<TARGET_FILE:rocksph>;ROCKSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR};ROCKSPH_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
# The longest tests start first (COST: about their seconds on 2 cores), so that -j2 does not end on
# one of them alone.
set_tests_properties(cli.gate_golden cli.golden_gate PROPERTIES COST 150)
set_tests_properties(cli.output_set PROPERTIES COST 25)
set_tests_properties(cli.tampered_documents PROPERTIES COST 120)
# Mutation testing builds its own copy and runs the suite once per mutant: more than 25 minutes.
set_tests_properties(cli.mutate PROPERTIES TIMEOUT 5400)
# The full solution-verification study, both refinement paths: about 70 min idle, longer loaded.
set_tests_properties(cli.converge_study PROPERTIES TIMEOUT 10800)
# The main job in full, its report against the committed one: about 13 min idle.
set_tests_properties(cli.report_regenerated PROPERTIES TIMEOUT 3600)
# The objectivity study at reduced size: about 10 min.
set_tests_properties(cli.objectivity_study PROPERTIES TIMEOUT 3600)
