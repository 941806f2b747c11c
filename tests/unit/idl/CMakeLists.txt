# idl/ tests (no Fast DDS, no generated code).
#   test_msg_to_idl (unit): the .msg -> .idl generator on small fixtures, run with cmake -P.
fahv_add_gtest(test_msg_to_idl SOURCES msg_to_idl_test.cpp DEPS fahv_test_support LABEL unit)
target_compile_definitions(test_msg_to_idl PRIVATE
  FAHV_CMAKE_COMMAND="${CMAKE_COMMAND}"
  FAHV_MSG_TO_IDL="${FAHV_MSG_TO_IDL}")
