# fahv::transport tests.
#   test_generated_msg_types (integration): the generated types are exactly the
#     idl/**/msg/*.msg files, with their ROS 2 DDS names and the fields the
#     recorder reads from the .msg files.
#   test_transport (integration): round trips over DDS, a peer killed with
#     SIGKILL (transport_peer_helper); each test on its own DDS domain (110-119).
fahv_add_gtest(test_generated_msg_types SOURCES generated_msg_types_test.cpp
  DEPS fahv::msgs fahv::recording LABEL integration)
target_compile_definitions(test_generated_msg_types PRIVATE
  FAHV_IDL_SOURCE_DIR="${FAHV_IDL_SOURCE_DIR}"
  FAHV_IDL_GENERATED_DIR="${FAHV_IDL_GENERATED_DIR}"
  FAHV_IDL_GEN_DIR="${FAHV_IDL_GEN_DIR}")

add_executable(transport_peer_helper transport_peer_helper.cpp)
target_link_libraries(transport_peer_helper PRIVATE fahv::transport fahv::node fahv_warnings)

fahv_add_gtest(test_transport SOURCES transport_test.cpp DEPS fahv::transport fahv::node fahv_test_support LABEL integration TIMEOUT 120)
add_dependencies(test_transport transport_peer_helper)
target_compile_definitions(test_transport PRIVATE FAHV_PEER_HELPER="$<TARGET_FILE:transport_peer_helper>")

# Observable-lane writers and slow Fast DDS readers: what each reader missed (DDS domain 198).
fahv_add_gtest(test_observer_losses SOURCES observer_losses_test.cpp DEPS fahv::transport LABEL integration TIMEOUT 120)
