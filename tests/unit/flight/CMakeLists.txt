fahv_add_gtest(test_flight SOURCES run_config_test.cpp summary_test.cpp config_schema_test.cpp result_fields_test.cpp
  trace_test.cpp
  DEPS fahv::flight fahv::synthesis fahv_test_support LABEL unit)
# FlightMetrics and the step logic of the three nodes, on the gains of one real
# synthesis of the shipped files (fahv_synthesis_fixture, tests/unit/synthesis).
fahv_add_gtest(test_flight_metrics SOURCES flight_metrics_test.cpp
  DEPS fahv::flight fahv_synthesis_fixture LABEL unit)
fahv_add_gtest(test_flight_processes SOURCES processes_test.cpp
  DEPS fahv::flight fahv_synthesis_fixture LABEL unit)
