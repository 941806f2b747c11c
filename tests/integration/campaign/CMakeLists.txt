# fahv_campaign end to end on the smoke campaign (8 flights x 5 s): the same
# runs.csv (but wall time) for --jobs 1, --jobs 2 and mpirun -np 2; a campaign
# killed with SIGKILL and resumed equals an uninterrupted one.
fahv_add_gtest(test_campaign_integration SOURCES campaign_integration_test.cpp
  DEPS fahv_test_support LABEL integration TIMEOUT 240)
add_dependencies(test_campaign_integration fahv_campaign synthesis_tool)
if(FAHV_WITH_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_campaign_integration PRIVATE FAHV_TEST_MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()
