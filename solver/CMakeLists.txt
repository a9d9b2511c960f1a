# The compact SPH solver: physics only, no file or terminal I/O.
file(GLOB ROCKSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rocksph_solver STATIC ${ROCKSPH_SOLVER_SOURCES})
# The solver's include root holds only solver/ (a link), not the source tree: code that links the
# solver cannot reach verification/ headers past the layers (verification/CMakeLists.txt).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/layers/solver)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers/solver/solver SYMBOLIC)
target_include_directories(rocksph_solver PUBLIC ${CMAKE_BINARY_DIR}/layers/solver ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rocksph_solver PUBLIC Eigen3::Eigen GSL::gsl OpenMP::OpenMP_CXX)
# The solver's files are compiled one by one, never as a unity build (CMakeLists.txt, ROCKSPH_UNITY):
# what the compiler sees of each is what it saw when the goldens were blessed.
set_target_properties(rocksph_solver PROPERTIES UNITY_BUILD OFF)
