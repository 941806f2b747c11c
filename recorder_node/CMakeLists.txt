# recorder_node: records every fahvsim topic to MCAP (see main.cpp).
add_executable(recorder_node main.cpp)
target_link_libraries(recorder_node PRIVATE fahv::transport fahv::recording fahv_cli11 fahv_warnings)
