# bench_recorder_overhead: steps/s of the distributed lockstep loop (three node
# processes) without and with recorder_node, alternating, in one run.
add_executable(bench_recorder_overhead main.cpp)
target_link_libraries(bench_recorder_overhead PRIVATE fahv_test_support fahv_warnings)
target_include_directories(bench_recorder_overhead PRIVATE ${CMAKE_SOURCE_DIR}/benchmarks/support)
target_compile_definitions(bench_recorder_overhead PRIVATE FAHV_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_recorder_overhead recorder_node plant_node reference_node controller_node synthesis_tool)
