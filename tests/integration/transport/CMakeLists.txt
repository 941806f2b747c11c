# fahv::transport tests.
#   test_msg_idl_consistency (unit): every .msg and its .idl declare the same fields.
#   test_transport_unit (unit): QoS values, rosbag2 QoS YAML, conversions (no DDS traffic).
#   test_transport (integration): round trips over DDS, a peer killed with
#     SIGKILL (transport_peer_helper); each test on its own DDS domain (110-119).
fahv_add_gtest(test_msg_idl_consistency SOURCES msg_idl_consistency_test.cpp LABEL unit)

fahv_add_gtest(test_transport_unit SOURCES transport_unit_test.cpp DEPS fahv::transport fahv::lockstep LABEL unit)

add_executable(transport_peer_helper transport_peer_helper.cpp)
target_link_libraries(transport_peer_helper PRIVATE fahv::transport fahv::lockstep fahv_warnings)

fahv_add_gtest(test_transport SOURCES transport_test.cpp DEPS fahv::transport fahv::lockstep fahv_test_support LABEL integration TIMEOUT 120)
add_dependencies(test_transport transport_peer_helper)
target_compile_definitions(test_transport PRIVATE FAHV_PEER_HELPER="$<TARGET_FILE:transport_peer_helper>")
