# bench_mcap_writer: 300k PlantState-sized messages per compression; prints messages/s and MB/s.
add_executable(bench_mcap_writer main.cpp)
target_link_libraries(bench_mcap_writer PRIVATE fahv::recording fahv_warnings)
