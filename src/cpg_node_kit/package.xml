<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cpg_node_kit</name>
  <version>0.1.0</version>
  <description>What the workspace's three nodes share: main/shutdown, YAML parameters, rejection log, diagnostics, sample windows and the joint_targets contract of the bridges.</description>
  <maintainer email="maintainers@cpg-locomotion.dev">CPG locomotion maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>cpg_core</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
