<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>curiosity_bringup</name>
  <version>0.2.0</version>
  <description>Bring-up of a whole experiment on the simulator: starts every node, shows progress, ends with the report.</description>
  <maintainer email="maintainers@curious-cozmo.invalid">Curious Cozmo maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>curiosity_msgs</exec_depend>
  <exec_depend>curiosity_common</exec_depend>
  <exec_depend>curiosity</exec_depend>
  <exec_depend>curiosity_core</exec_depend>
  <exec_depend>curiosity_bag</exec_depend>
  <exec_depend>curiosity_report</exec_depend>
  <exec_depend>cozmo_bridge</exec_depend>
  <exec_depend>perception</exec_depend>
  <exec_depend>grounding</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- launch/*.launch.xml under a real ROS 2 (this venv's ros2 launch is tools/ros2cli's) -->
  <exec_depend>ros2launch</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- dask and distributed (the sweep's jobs option, a Dask cluster) have no rosdep key: pip,
       ros2_ws/requirements.txt. -->

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
