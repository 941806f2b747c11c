# The controllers themselves live in libfahv/fahv/control (one folder each) so
# that the in-process runner flies the same code; this program serves any of
# them on the lockstep topics, chosen by --controller or the configuration.
add_executable(controller_node main.cpp)
target_link_libraries(controller_node PRIVATE fahv::lockstep fahv_warnings)
target_compile_definitions(controller_node PRIVATE FAHV_DEFAULT_SIM="${FAHV_CONFIG_DIR}/sim.yaml")
