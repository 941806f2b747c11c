# What tests and benchmarks share (header-only): child_process.hpp, the one
# helper that starts, logs, kills and reaps a child process, and
# compression_params.hpp, the MCAP compressions as a gtest parameter.
add_library(fahv_test_support INTERFACE)
target_include_directories(fahv_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# A participant that intrudes on a flight (a second controller, a lockstep-lane
# reader that leaves, a slow observer): for the flight fault tests and
# scripts/fault_table.sh.
add_executable(fahv_stray_participant stray_participant.cpp)
target_link_libraries(fahv_stray_participant PRIVATE fahv::lockstep fahv_warnings)

# A userspace Ethernet bridge that drops and delays frames at random (the
# kernel here has no netem): for scripts/loss_table.sh.
add_executable(fahv_loss_bridge loss_bridge.cpp)
target_link_libraries(fahv_loss_bridge PRIVATE Threads::Threads fahv_warnings)
