fahv_add_gtest(test_gains SOURCES provenance_test.cpp DEPS fahv::gains LABEL unit)
# gains_io: write/read round trips on gains from a real synthesis.
fahv_add_gtest(test_gains_io SOURCES gains_io_test.cpp DEPS fahv_synthesis_fixture LABEL unit TIMEOUT 300)
# gains_check: the relations of the synthesis re-checked on a real file.
fahv_add_gtest(test_gains_check SOURCES gains_check_test.cpp DEPS fahv_synthesis_fixture LABEL unit TIMEOUT 300)
