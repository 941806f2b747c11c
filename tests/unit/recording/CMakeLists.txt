fahv_add_gtest(test_recording
  SOURCES crc32_test.cpp mcap_roundtrip_test.cpp mcap_recovery_test.cpp msg_schema_test.cpp cdr_decoder_test.cpp cdr_fields_test.cpp
    type_hash_test.cpp rosbag2_metadata_test.cpp source_check_test.cpp
  DEPS fahv::recording fahv_msgs fahv_test_support ${FAHV_YAML_TARGET} LABEL unit)
# Schema texts of rosbag2's own layout (tests/fixtures/ros2msg/README.md).
target_compile_definitions(test_recording PRIVATE
  FAHV_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/tests/fixtures")
