fahv_add_module(sim
  SOURCES integrator.cpp plant_integrator.cpp erk_integrator.cpp arkode_erk_integrator.cpp
          eigen_dense_solver.cpp
  DEPS fahv::model fahv_sundials)
