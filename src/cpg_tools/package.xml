<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cpg_tools</name>
  <version>0.1.0</version>
  <description>Offline tools around cpg_core: the paper figures (cpg_figures), the reference gait and its CPG mapping (cpg_reference), ERS-7 leg kinematics.</description>
  <maintainer email="maintainers@cpg-locomotion.dev">CPG locomotion maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>cpg_core</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>  <!-- cpg_tools.figures (cpg_figures) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
