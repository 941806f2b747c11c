# The runtime (every node and the in-process runner) links no offline
# optimizer: Ipopt, CSDP (libsdp) and SLICOT belong to synthesis_tool alone.
# synthesis_tool itself is the control that the check sees them.
set(fahv_optimizer_regex "ipopt|sdp|slicot")
add_test(NAME runtime_links_no_optimizer
  COMMAND ${CMAKE_COMMAND}
    "-DBINARIES=$<TARGET_FILE:plant_node>;$<TARGET_FILE:controller_node>;$<TARGET_FILE:reference_node>;$<TARGET_FILE:recorder_node>;$<TARGET_FILE:fahv_inprocess>"
    -DFORBIDDEN=${fahv_optimizer_regex}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_shared_libs.cmake)
add_test(NAME runtime_deps_check_sees_optimizers
  COMMAND ${CMAKE_COMMAND}
    "-DBINARIES=$<TARGET_FILE:synthesis_tool>"
    -DFORBIDDEN=${fahv_optimizer_regex} -DEXPECT_PRESENT=ON
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_shared_libs.cmake)
set_tests_properties(runtime_links_no_optimizer runtime_deps_check_sees_optimizers
  PROPERTIES LABELS integration TIMEOUT 60)
