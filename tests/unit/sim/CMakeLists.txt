fahv_add_gtest(test_plant_integrator SOURCES plant_integrator_test.cpp DEPS fahv::sim LABEL unit)
