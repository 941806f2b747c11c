fahv_add_module(config
  SOURCES yaml_reader.cpp
  DEPS ${FAHV_YAML_TARGET} Eigen3::Eigen)
