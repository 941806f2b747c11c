add_executable(fahv_model_report main.cpp)
target_link_libraries(fahv_model_report PRIVATE fahv::model fahv::app fahv_warnings)
target_compile_definitions(fahv_model_report PRIVATE FAHV_DEFAULT_VEHICLE="${FAHV_CONFIG_DIR}/vehicle.yaml")
