# idl/ tests (no Fast DDS, no generated code, no ROS 2).
#   test_msg_to_idl (unit): the .msg -> .idl generator on small fixtures, run with cmake -P.
fahv_add_gtest(test_msg_to_idl SOURCES msg_to_idl_test.cpp DEPS fahv_test_support LABEL unit)
target_compile_definitions(test_msg_to_idl PRIVATE
  FAHV_CMAKE_COMMAND="${CMAKE_COMMAND}"
  FAHV_MSG_TO_IDL="${FAHV_MSG_TO_IDL}")

#   test_fahv_msgs_package (unit): idl/fahv_msgs is a buildable ROS 2 interface
#     package (package.xml, its CMakeLists.txt) that fahvsim's build never enters.
fahv_add_gtest(test_fahv_msgs_package SOURCES fahv_msgs_package_test.cpp DEPS fahv::recording LABEL unit)
target_compile_definitions(test_fahv_msgs_package PRIVATE
  FAHV_IDL_SOURCE_DIR="${FAHV_IDL_SOURCE_DIR}"
  FAHV_PROJECT_VERSION="${fahvsim_VERSION}")
