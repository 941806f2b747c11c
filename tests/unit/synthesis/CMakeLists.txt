fahv_add_gtest(test_synthesis
  SOURCES synthesis_fixture.cpp trim_test.cpp reference_model_test.cpp lmi_test.cpp
          gains_io_test.cpp design_config_test.cpp integral_design_test.cpp
  DEPS fahv::synthesis fahv::control LABEL unit TIMEOUT 300)
