# bench_synthesis: wall time of the whole synthesis (run_synthesis), target < 2 s.
add_executable(bench_synthesis bench_synthesis.cpp)
target_link_libraries(bench_synthesis PRIVATE fahv::synthesis fahv_warnings)
target_compile_definitions(bench_synthesis PRIVATE FAHV_CONFIG_DIR="${FAHV_CONFIG_DIR}")
