fahv_add_gtest(test_controllers SOURCES controllers_test.cpp bounded_adaptation_test.cpp DEPS fahv::control LABEL unit)
