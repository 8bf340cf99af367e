<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>curiosity_common</name>
  <version>0.2.0</version>
  <description>What several packages of the graph must agree on: topic names, motor bounds, turn status, the nothing-seen vector, the object-in-view rule, QoS profiles, the node main() and a race-free ActionClient.</description>
  <maintainer email="maintainers@curious-cozmo.invalid">Curious Cozmo maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>curiosity_msgs</test_depend>
  <test_depend>ament_index_python</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
