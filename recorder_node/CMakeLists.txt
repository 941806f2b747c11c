# recorder_node: records every fahvsim topic to MCAP (see main.cpp).
add_executable(recorder_node main.cpp recorder.cpp bag_files.cpp)
target_link_libraries(recorder_node PRIVATE fahv::app fahv::transport fahv::recording fahv_warnings)
