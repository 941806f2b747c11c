# synthesis_tool: vehicle.yaml + design.yaml -> gains file (method.md §3-6).
add_executable(synthesis_tool main.cpp)
target_link_libraries(synthesis_tool PRIVATE fahv::synthesis fahv::app fahv_warnings)
target_compile_definitions(synthesis_tool PRIVATE FAHV_CONFIG_DIR="${FAHV_CONFIG_DIR}")
