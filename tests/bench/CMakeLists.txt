# Speed is measured here, never asserted in a timed test: `cmake --build build --target bench`.
add_executable(rocksph_bench ${CMAKE_CURRENT_SOURCE_DIR}/solver_bench.cpp)
target_link_libraries(rocksph_bench PRIVATE rocksph_solver benchmark::benchmark)
add_custom_target(bench COMMAND rocksph_bench --benchmark_counters_tabular=true DEPENDS rocksph_bench USES_TERMINAL)
