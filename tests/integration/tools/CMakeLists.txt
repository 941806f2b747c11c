# The programs as a user runs them: exit codes, usage errors, fahv_config,
# fahv_bag on a run folder, gains checked against the vehicle flown.
fahv_add_gtest(test_programs SOURCES programs_test.cpp DEPS fahv::app LABEL integration TIMEOUT 120)
add_dependencies(test_programs fahv_config_tool fahv_inprocess plant_node fahv_bag synthesis_tool)
target_compile_definitions(test_programs PRIVATE
  FAHV_CONFIG_TOOL="$<TARGET_FILE:fahv_config_tool>"
  FAHV_INPROCESS="$<TARGET_FILE:fahv_inprocess>"
  FAHV_PLANT_NODE="$<TARGET_FILE:plant_node>"
  FAHV_BAG="$<TARGET_FILE:fahv_bag>"
  FAHV_SYNTHESIS_TOOL="$<TARGET_FILE:synthesis_tool>")

# Every bad input of one table against the real programs (issue: none crashes,
# none is accepted, each gives its exact error).
fahv_add_gtest(test_bad_inputs SOURCES bad_inputs_test.cpp
  DEPS fahv::app fahv::gains fahv::recording fahv_test_support LABEL integration TIMEOUT 300)
add_dependencies(test_bad_inputs fahv_config_tool fahv_inprocess plant_node fahv_bag synthesis_tool
  recorder_node fahv_campaign fahv_model_report)
target_compile_definitions(test_bad_inputs PRIVATE
  FAHV_CONFIG_TOOL="$<TARGET_FILE:fahv_config_tool>"
  FAHV_INPROCESS="$<TARGET_FILE:fahv_inprocess>"
  FAHV_PLANT_NODE="$<TARGET_FILE:plant_node>"
  FAHV_BAG="$<TARGET_FILE:fahv_bag>"
  FAHV_SYNTHESIS_TOOL="$<TARGET_FILE:synthesis_tool>"
  FAHV_RECORDER_NODE="$<TARGET_FILE:recorder_node>"
  FAHV_CAMPAIGN="$<TARGET_FILE:fahv_campaign>"
  FAHV_MODEL_REPORT="$<TARGET_FILE:fahv_model_report>")

# The generated configuration reference is the committed one.
add_test(NAME configuration_reference_is_current
  COMMAND ${CMAKE_COMMAND} -DFAHV_CONFIG_TOOL=$<TARGET_FILE:fahv_config_tool>
          -DDOC=${CMAKE_SOURCE_DIR}/docs/configuration.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_configuration_doc.cmake)
set_tests_properties(configuration_reference_is_current PROPERTIES LABELS integration TIMEOUT 60)
