# DDS-Security with the real node programs and files from
# scripts/make_security.sh (DDS domains 164-165, 190-195).
fahv_add_gtest(test_e2e_security SOURCES security_e2e_test.cpp
  DEPS fahv::flight fahv_test_support LABEL e2e TIMEOUT 300 SERIAL)
target_include_directories(test_e2e_security PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
add_dependencies(test_e2e_security plant_node reference_node controller_node recorder_node
  synthesis_tool fahv_bag fahv_config_tool fahv_stray_participant)
# A second DDS vendor without certificates, when Cyclone DDS is built
# (tests/e2e/observer/CMakeLists.txt).
if(TARGET cyclone_observer)
  add_dependencies(test_e2e_security cyclone_observer)
  target_compile_definitions(test_e2e_security PRIVATE
    CYCLONE_OBSERVER="$<TARGET_FILE:cyclone_observer>")
endif()
