# bench_gains_check: the time to read a gains file (parse, content digest, every
# relation of the synthesis re-checked) and of the relations alone; target well
# under 1 s (Google Benchmark).
add_executable(bench_gains_check bench_gains_check.cpp)
target_link_libraries(bench_gains_check PRIVATE fahv::synthesis benchmark::benchmark fahv_warnings)
target_compile_definitions(bench_gains_check PRIVATE FAHV_CONFIG_DIR="${FAHV_CONFIG_DIR}")
