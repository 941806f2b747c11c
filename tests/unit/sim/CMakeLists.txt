fahv_add_gtest(test_plant_integrator SOURCES plant_integrator_test.cpp DEPS fahv::sim LABEL unit)
fahv_add_gtest(test_eigen_dense_solver SOURCES eigen_dense_solver_test.cpp DEPS fahv::sim LABEL unit)
fahv_add_gtest(test_erk_integrator SOURCES erk_integrator_test.cpp DEPS fahv::sim LABEL unit)
