# recorder_node end to end: the lockstep node executables and the recorder as
# separate processes (DDS domains 150-159), the recording read back by the C++
# McapReader and the independent npm reader (tools/npm/verify_mcap.mjs).
find_program(FAHV_NODE_EXECUTABLE node)
if(NOT FAHV_NODE_EXECUTABLE)
  set(FAHV_NODE_EXECUTABLE "")  # the npm checks fail and say so
endif()

fahv_add_gtest(test_recorder_e2e
  SOURCES recorder_e2e_test.cpp
  DEPS fahv::app fahv::recording fahv::transport fahv_test_support ${FAHV_YAML_TARGET} LABEL e2e TIMEOUT 240)
add_dependencies(test_recorder_e2e recorder_node plant_node reference_node controller_node synthesis_tool)
target_compile_definitions(test_recorder_e2e PRIVATE FAHV_NODE="${FAHV_NODE_EXECUTABLE}")

# kill -9 of each lockstep node: the recording holds every step flown up to the
# fault; kill -9 of the recorder: fahv_bag recover gives an indexed file (DDS
# domains 200-203).
fahv_add_gtest(test_kill_flush_e2e
  SOURCES kill_flush_e2e_test.cpp
  DEPS fahv::app fahv::recording fahv_test_support LABEL e2e TIMEOUT 240)
add_dependencies(test_kill_flush_e2e recorder_node plant_node reference_node controller_node
  synthesis_tool fahv_bag)
target_compile_definitions(test_kill_flush_e2e PRIVATE FAHV_NODE="${FAHV_NODE_EXECUTABLE}")

# The USER_DATA ROS 2 reads (participant enclave, endpoint type hashes), read
# back by a plain Fast DDS participant's discovery during real runs (DDS
# domains 130-131).
fahv_add_gtest(test_ros_user_data_e2e
  SOURCES ros_user_data_e2e_test.cpp
  DEPS fahv::transport fahv::recording fahv_test_support ${FAHV_YAML_TARGET} LABEL e2e TIMEOUT 180)
add_dependencies(test_ros_user_data_e2e recorder_node plant_node reference_node controller_node
  synthesis_tool)

# Forged batch samples during a fly.sh flight (a participant claiming the
# flight, another flight's id, a wildcard partition): the recording equals a
# solo flight's and the forgers are reported with their counts (DDS domains
# 160-163).
fahv_add_gtest(test_forged_sources_e2e
  SOURCES forged_sources_e2e_test.cpp
  DEPS fahv::recording fahv_test_support LABEL e2e TIMEOUT 400 SERIAL)
target_include_directories(test_forged_sources_e2e PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_forged_sources_e2e recorder_node plant_node reference_node controller_node
  synthesis_tool fahv_bag fahv_config_tool fahv_stray_participant)
