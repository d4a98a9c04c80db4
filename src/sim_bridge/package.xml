<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>sim_bridge</name>
  <version>0.1.0</version>
  <description>PyBullet simulation of a Sony AIBO ERS-7 driven by joint targets over ROS 2.</description>
  <maintainer email="maintainers@cpg-locomotion.dev">CPG locomotion maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>cpg_core</exec_depend>
  <exec_depend>cpg_node_kit</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>  <!-- viz_node -->
  <exec_depend>tf2_msgs</exec_depend>  <!-- viz_node's /tf (ROS installs; optional with the PyPI wheels) -->
  <exec_depend>python3-pil</exec_depend>  <!-- sim_bridge.render -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pybullet</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>  <!-- sim_bridge.report -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
