# fahv_bag: inspect MCAP recordings (info), export them to CSV (export), rewrite a
# cut one as a complete file (recover).
add_executable(fahv_bag main.cpp info_command.cpp export_command.cpp recover_command.cpp)
target_link_libraries(fahv_bag PRIVATE fahv::recording fahv::app fahv_warnings)
