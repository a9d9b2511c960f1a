# The harness: analytic checks, golden comparison, reports, run files; and the rocksph CLI.
file(GLOB ROCKSPH_VERIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rocksph_verification STATIC ${ROCKSPH_VERIFICATION_SOURCES})
target_link_libraries(rocksph_verification PUBLIC rocksph_solver nlohmann_json::nlohmann_json OpenSSL::Crypto)

file(GLOB ROCKSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rocksph ${ROCKSPH_CLI_SOURCES})
target_link_libraries(rocksph PRIVATE rocksph_verification CLI11::CLI11)
if(ROCKSPH_MPI)
  target_compile_definitions(rocksph PRIVATE ROCKSPH_WITH_MPI=1)
  target_link_libraries(rocksph PRIVATE MPI::MPI_CXX)
endif()
# The binary at a fixed place in the build tree, so scripts and tests can find it.
set_target_properties(rocksph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(rocksph PRIVATE ROCKSPH_VERSION_STRING="${PROJECT_VERSION}")
