# Observers with the ROS 2 default reader QoS (keep last 10) against real node
# processes: observer_probe is a second DDS program (DDS domains 211-213, 215).
add_executable(observer_probe observer_probe.cpp)
target_link_libraries(observer_probe PRIVATE fahv_msgs fahv_warnings)

fahv_add_gtest(test_observer_e2e SOURCES observer_e2e_test.cpp
  DEPS fahv::flight fahv_test_support LABEL e2e TIMEOUT 300)
target_include_directories(test_observer_e2e PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_observer_e2e observer_probe plant_node reference_node controller_node
  synthesis_tool)
target_compile_definitions(test_observer_e2e PRIVATE PROBE="$<TARGET_FILE:observer_probe>")

# The same observer on a second DDS vendor, Eclipse Cyclone DDS (Debian
# packages cyclonedds-dev and cyclonedds-tools, which scripts/setup.sh
# installs): built and tested only when CMake finds it.
find_package(CycloneDDS QUIET CONFIG)
find_program(FAHV_IDLC idlc)
if(CycloneDDS_FOUND AND FAHV_IDLC)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
  file(GLOB fahv_observed_msgs ${CMAKE_SOURCE_DIR}/idl/*/msg/*.msg)
  add_custom_command(
    OUTPUT ${gen}/fahv_cyclone_types.c ${gen}/fahv_cyclone_types.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${CMAKE_COMMAND} -DIDL_ROOT=${FAHV_IDL_GENERATED_DIR} -DOUT=${gen}/fahv_cyclone_types.idl
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_idl.cmake
    COMMAND ${FAHV_IDLC} -t -o ${gen} ${gen}/fahv_cyclone_types.idl
    DEPENDS fahv_msgs ${fahv_observed_msgs} ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_idl.cmake
    COMMENT "idlc: Cyclone DDS types of the observed topics"
    VERBATIM)
  add_executable(cyclone_observer cyclone_observer.c ${gen}/fahv_cyclone_types.c)
  target_include_directories(cyclone_observer PRIVATE ${gen})
  target_link_libraries(cyclone_observer PRIVATE CycloneDDS::ddsc)
  add_dependencies(test_observer_e2e cyclone_observer)
  target_compile_definitions(test_observer_e2e PRIVATE
    CYCLONE_OBSERVER="$<TARGET_FILE:cyclone_observer>")
endif()

# ROS 2 tools of each distribution (rmw_fastrtps Humble and Jazzy set-ups,
# rmw_cyclonedds Jazzy's LOCALHOST set-up) watching flights of scripts/fly.sh
# (DDS domains 133-134).
fahv_add_gtest(test_ros_distro_e2e SOURCES ros_distro_e2e_test.cpp
  DEPS fahv::flight fahv_test_support LABEL e2e TIMEOUT 600)
target_include_directories(test_ros_distro_e2e PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_ros_distro_e2e observer_probe plant_node reference_node controller_node
  recorder_node synthesis_tool fahv_config fahv_bag)
target_compile_definitions(test_ros_distro_e2e PRIVATE PROBE="$<TARGET_FILE:observer_probe>")
if(TARGET cyclone_observer)
  add_dependencies(test_ros_distro_e2e cyclone_observer)
  target_compile_definitions(test_ros_distro_e2e PRIVATE
    CYCLONE_OBSERVER="$<TARGET_FILE:cyclone_observer>")
endif()

# Observers that do not keep up (stalled, 5 ms per sample, SIGSTOPped) beside
# one that does, on flights of scripts/fly.sh (DDS domains 168-169).
fahv_add_gtest(test_slow_observer_e2e SOURCES slow_observer_e2e_test.cpp
  DEPS fahv::flight fahv_test_support LABEL e2e TIMEOUT 600)
target_include_directories(test_slow_observer_e2e PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_slow_observer_e2e observer_probe plant_node reference_node controller_node
  recorder_node synthesis_tool fahv_config fahv_bag)
target_compile_definitions(test_slow_observer_e2e PRIVATE PROBE="$<TARGET_FILE:observer_probe>")
