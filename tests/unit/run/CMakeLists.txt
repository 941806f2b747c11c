fahv_add_gtest(test_run SOURCES run_config_test.cpp summary_test.cpp DEPS fahv::run LABEL unit)
