# The compact SPH solver: physics only, no file or terminal I/O.
file(GLOB ROCKSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rocksph_solver STATIC ${ROCKSPH_SOLVER_SOURCES})
target_include_directories(rocksph_solver PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rocksph_solver PUBLIC Eigen3::Eigen GSL::gsl OpenMP::OpenMP_CXX)
