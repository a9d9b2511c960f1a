# The harness in layers, each folder a library (docs/developing.md, Layout and layers). A layer sees the headers of the
# layers it links and no others: its include root build/layers/NAME holds one link,
# verification/NAME -> this folder, and include roots travel along target_link_libraries only. A
# lower layer that includes a higher layer's header therefore does not compile ("No such file"), so
# the links below are the layering, and tests/cli/layers.sh checks every pair.
function(rocksph_layer name)
  set(root ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root}/verification)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${root}/verification/${name} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(rocksph_${name} STATIC ${sources})
  target_include_directories(rocksph_${name} PUBLIC ${root})
  target_link_libraries(rocksph_${name} PUBLIC ${ARGN})
  rocksph_precompile_headers(rocksph_${name} <nlohmann/json.hpp>)
  rocksph_harness_target(rocksph_${name})
  # For tests/cli/layers.sh: every include root the layer compiles with.
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layers/${name}.includes
       CONTENT "$<JOIN:$<TARGET_PROPERTY:rocksph_${name},INCLUDE_DIRECTORIES>,\n>\n")
endfunction()

# documents: the files rocksph reads and writes (JSON, configs, results, provenance, output sets).
rocksph_layer(documents rocksph_solver nlohmann_json::nlohmann_json OpenSSL::Crypto)
# checks: the paper's numbers and the checks against them and against analytic solutions.
rocksph_layer(checks rocksph_documents)
# golden: one run against its golden.
rocksph_layer(golden rocksph_checks)
# ensemble: schemes x seeds, the runner and the statistics; the golden ensemble.
rocksph_layer(ensemble rocksph_checks)
# convergence: the solution-verification study over dx and h/dx.
rocksph_layer(convergence rocksph_ensemble)
# gate: the statistical gate and its calibration.
rocksph_layer(gate rocksph_ensemble)
# report: the reproducibility report and every section of it, the figures (gnuplot); the gate's
# section reads the committed calibration through the gate's typed reader.
rocksph_layer(report rocksph_golden rocksph_ensemble rocksph_gate)

add_library(rocksph_verification INTERFACE)
target_link_libraries(rocksph_verification INTERFACE rocksph_report rocksph_gate rocksph_convergence)

# cli: the command line, each command in its own file (registered at start-up, so the objects go
# into the executable itself, not a library the linker could leave out).
set(cli_root ${CMAKE_BINARY_DIR}/layers/cli)
file(MAKE_DIRECTORY ${cli_root}/verification)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/cli ${cli_root}/verification/cli SYMBOLIC)
file(GLOB ROCKSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rocksph ${ROCKSPH_CLI_SOURCES})
target_include_directories(rocksph PRIVATE ${cli_root})
target_link_libraries(rocksph PRIVATE rocksph_verification CLI11::CLI11)
rocksph_precompile_headers(rocksph <nlohmann/json.hpp> <CLI/CLI.hpp>)
rocksph_harness_target(rocksph)
if(ROCKSPH_HARNESS_OPTIMIZATION)
  # The compiler macros in every output's provenance are those of the build's level (CMakeLists.txt);
  # no precompiled header for this file, whose level differs from its library's.
  set_source_files_properties(documents/provenance.cpp PROPERTIES COMPILE_OPTIONS "${CMAKE_CXX_FLAGS_RELEASE}"
                              SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
endif()
if(ROCKSPH_MPI)
  target_compile_definitions(rocksph PRIVATE ROCKSPH_WITH_MPI=1)
  target_link_libraries(rocksph PRIVATE MPI::MPI_CXX)
endif()
# The binary at a fixed place in the build tree, so scripts and tests can find it.
set_target_properties(rocksph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(rocksph PRIVATE ROCKSPH_VERSION_STRING="${PROJECT_VERSION}")
