<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cpg_bringup</name>
  <version>0.1.0</version>
  <description>System bring-up: the CPG node with the simulated or the real robot, and the RViz view.</description>
  <maintainer email="maintainers@cpg-locomotion.dev">CPG locomotion maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- what bringup.launch.py and view.launch.py start -->
  <exec_depend>cpg_core</exec_depend>
  <exec_depend>cpg_ros</exec_depend>
  <exec_depend>sim_bridge</exec_depend>
  <exec_depend>aibo_bridge</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz2</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
