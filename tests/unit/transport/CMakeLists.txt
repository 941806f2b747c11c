# QoS values, rosbag2 QoS YAML, message conversions, the stop flag: no DDS traffic.
fahv_add_gtest(test_transport_unit SOURCES transport_unit_test.cpp DEPS fahv::transport fahv::node LABEL unit)
# The ACKNACK reader, the acknowledgment ledger and the per-reader loss count.
fahv_add_gtest(test_reader_losses SOURCES reader_losses_test.cpp DEPS fahv::transport LABEL unit)
