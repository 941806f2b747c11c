fahv_add_gtest(test_reference_generator SOURCES reference_generator_test.cpp DEPS fahv::reference LABEL unit)
