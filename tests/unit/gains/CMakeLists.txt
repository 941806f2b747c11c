fahv_add_gtest(test_gains SOURCES provenance_test.cpp DEPS fahv::gains LABEL unit)
