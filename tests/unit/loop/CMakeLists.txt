fahv_add_gtest(test_loop SOURCES run_config_test.cpp summary_test.cpp DEPS fahv::loop LABEL unit)
