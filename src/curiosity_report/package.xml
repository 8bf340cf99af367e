<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>curiosity_report</name>
  <version>0.2.0</version>
  <description>The report of a run, from its bag alone: metrics, the grid, polar and progress figures, the WAC tables.</description>
  <maintainer email="maintainers@curious-cozmo.invalid">Curious Cozmo maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>curiosity_common</exec_depend>
  <exec_depend>curiosity_bag</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-pil</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <!-- Tests only: the polar plot's arena areas are checked against the simulator's own view.
       The report itself never imports the bridge (a leaf package); see view_areas.py. -->
  <test_depend>cozmo_bridge</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
