fahv_add_module(sim
  SOURCES plant_integrator.cpp eigen_dense_solver.cpp
  DEPS fahv::model fahv_sundials)
