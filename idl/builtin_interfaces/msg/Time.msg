# builtin_interfaces/msg/Time, as in ROS 2 (time since the start of the simulation here).
int32 sec
uint32 nanosec
