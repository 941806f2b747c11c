# Recording across programs: the C++ writer checked by the independent npm
# reader (tools/npm), a writer killed with SIGKILL, and fahv_bag export feeding
# scripts/plot_run.sh.
find_program(FAHV_NODE_EXECUTABLE node)
if(NOT FAHV_NODE_EXECUTABLE)
  set(FAHV_NODE_EXECUTABLE "")  # the tests fail and say so
endif()

add_executable(mcap_forever_writer forever_writer.cpp)
target_link_libraries(mcap_forever_writer PRIVATE fahv::recording fahv_warnings)

fahv_add_gtest(test_recording_integration
  SOURCES npm_reader_test.cpp kill_test.cpp plot_run_test.cpp ros_graph_npm_test.cpp
  DEPS fahv::recording fahv::transport fahv_test_support LABEL integration TIMEOUT 300)
add_dependencies(test_recording_integration mcap_forever_writer fahv_bag)
target_compile_definitions(test_recording_integration PRIVATE
  FAHV_NODE="${FAHV_NODE_EXECUTABLE}"
  FAHV_FOREVER_WRITER="$<TARGET_FILE:mcap_forever_writer>"
  FAHV_BAG="$<TARGET_FILE:fahv_bag>")
