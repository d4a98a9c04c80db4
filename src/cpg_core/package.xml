<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cpg_core</name>
  <version>0.1.0</version>
  <description>Coupled amplitude-controlled phase oscillator (CPG) network for quadruped gaits: gaits, transitions, joint mapping. Pure Python: numpy and PyYAML only (offline tools: cpg_tools).</description>
  <maintainer email="maintainers@cpg-locomotion.dev">CPG locomotion maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
