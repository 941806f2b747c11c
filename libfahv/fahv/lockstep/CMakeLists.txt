# The lockstep protocol over DDS: the loop's samples as messages, and the run
# loop of each node (plant, reference, controller). Node programs are thin
# mains around these. Depends on transport (the only Fast DDS user) and loop.
fahv_add_module(lockstep
  SOURCES message_conversion.cpp peer_guard.cpp node_cli.cpp plant_node_runtime.cpp
          reference_node_runtime.cpp controller_node_runtime.cpp
  DEPS fahv::loop fahv::transport fahv_cli11)
