fahv_add_module(reference
  SOURCES reference_generator.cpp reference_settings.cpp
  DEPS fahv::model fahv::config)
