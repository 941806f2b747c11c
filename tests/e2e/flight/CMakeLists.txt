# Flights on a shared network: loopback only, isolation between flights,
# intruders, faults that must not hang, namespaced flights seen by ROS 2-style
# observers (observer_probe) (DDS domains 216, 220-229).
fahv_add_gtest(test_e2e_flight SOURCES flight_e2e_test.cpp
  DEPS fahv::flight fahv_test_support LABEL e2e TIMEOUT 300)
target_include_directories(test_e2e_flight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_e2e_flight plant_node reference_node controller_node recorder_node
  synthesis_tool fahv_bag fahv_config_tool fahv_stray_participant observer_probe)
target_compile_definitions(test_e2e_flight PRIVATE PROBE="$<TARGET_FILE:observer_probe>")

# fly.sh --trace on a full disk (a tmpfs mounted by the test): FAILED names the
# cause (DDS domain 184).
fahv_add_gtest(test_e2e_full_disk SOURCES full_disk_e2e_test.cpp
  DEPS fahv_test_support LABEL e2e TIMEOUT 180)
target_include_directories(test_e2e_full_disk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_e2e_full_disk plant_node reference_node controller_node synthesis_tool
  fahv_config_tool)
