# Flights across hosts, emulated with two network namespaces and a veth pair
# (needs root; skipped with the reason otherwise). DDS domain 221.
add_test(NAME MultiHost.PlantAndControllerInTwoNamespacesEqualASingleHostFlight
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_e2e.sh ${CMAKE_BINARY_DIR} ${FAHV_CONFIG_DIR} 221)
set_tests_properties(MultiHost.PlantAndControllerInTwoNamespacesEqualASingleHostFlight PROPERTIES
  LABELS e2e TIMEOUT 240 SKIP_RETURN_CODE 77)
