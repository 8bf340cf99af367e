<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cozmo_bridge</name>
  <version>0.1.0</version>
  <description>The robot bridge: the simulated Cozmo arena (default) or the real Cozmo through the Anki SDK, behind a camera topic and motion actions.</description>
  <maintainer email="maintainers@curious-cozmo.invalid">Curious Cozmo maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>curiosity_msgs</exec_depend>
  <exec_depend>curiosity_common</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- The cozmo back-end also needs the Anki SDK (pip: cozmo 1.4.10; no rosdep key),
       imported only when that back-end is selected. -->

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
