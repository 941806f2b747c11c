fahv_add_module(sim
  SOURCES plant_integrator.cpp
  DEPS fahv::model fahv_sundials)
