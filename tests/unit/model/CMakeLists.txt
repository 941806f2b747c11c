fahv_add_gtest(test_vehicle_model
  SOURCES vehicle_model_test.cpp vehicle_params_test.cpp uncertainty_disturbance_test.cpp
  DEPS fahv::model LABEL unit)
