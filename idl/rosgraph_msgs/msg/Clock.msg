# rosgraph_msgs/msg/Clock, as in ROS 2: simulated time, published on /clock.
builtin_interfaces/Time clock
