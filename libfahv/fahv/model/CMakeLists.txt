# model: Eq. 1 and its parameters. Its headers need no YAML: only the loaders'
# sources read configuration.
fahv_add_module(model
  SOURCES vehicle_params.cpp vehicle_model.cpp uncertainty.cpp disturbance.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS fahv::config)
