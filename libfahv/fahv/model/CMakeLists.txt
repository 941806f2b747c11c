fahv_add_module(model
  SOURCES vehicle_params.cpp vehicle_model.cpp uncertainty.cpp disturbance.cpp
  DEPS fahv::config Eigen3::Eigen)
