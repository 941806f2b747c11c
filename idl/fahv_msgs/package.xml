<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- fahv_msgs for ROS 2 (Jazzy): build this folder in a colcon workspace so that
     ros2 topic echo and ros2 bag play decode fahvsim's topics and recordings.
     fahvsim's own build generates its types from the same msg/*.msg files and
     never reads this file. The version follows fahvsim's (project() in the
     top-level CMakeLists.txt; a test checks they agree). -->
<package format="3">
  <name>fahv_msgs</name>
  <version>0.1.0</version>
  <description>
    Message types of fahvsim, a distributed simulation of a flexible air-breathing
    hypersonic vehicle: plant state, reference and control per lockstep step, and
    their batches for the recorder. Fixed-size, stamps in the builtin_interfaces/Time layout.
  </description>
  <maintainer email="maintainers@users.noreply.fahvsim.example">fahvsim maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
