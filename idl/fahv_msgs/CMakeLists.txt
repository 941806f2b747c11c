# fahv_msgs for ROS 2 (Jazzy): fahvsim's message types as a rosidl interface
# package, for colcon in a ROS 2 workspace (see package.xml). fahvsim's own
# build never adds this folder: it generates its types from the same msg/*.msg
# files with ../msg_to_idl.cmake and fastddsgen, without ROS 2.
# builtin_interfaces/Time and rosgraph_msgs/Clock, which fahvsim also carries
# under idl/, are ROS 2's own packages and are not redefined here.
cmake_minimum_required(VERSION 3.8)
project(fahv_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)

# Every msg/*.msg, no more and no fewer (tests/unit/idl checks it).
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/PlantState.msg"
  "msg/Reference.msg"
  "msg/Control.msg"
  "msg/PlantStateBatch.msg"
  "msg/ReferenceBatch.msg"
  "msg/ControlBatch.msg"
  DEPENDENCIES builtin_interfaces)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
