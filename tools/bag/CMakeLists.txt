# fahv_bag: inspect MCAP recordings (info) and export them to CSV (export).
add_executable(fahv_bag main.cpp info_command.cpp export_command.cpp)
target_link_libraries(fahv_bag PRIVATE fahv::recording fahv::app fahv_warnings)
