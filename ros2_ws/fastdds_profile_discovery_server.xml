<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's Fast DDS profile for a graph whose discovery goes through a discovery server
  (ROS_DISCOVERY_SERVER set; ros2_ws/setup.bash exports FASTRTPS_DEFAULT_PROFILES_FILE to it
  then, unless set): ros2_ws/fastdds_profile.xml without its LARGE_DATA transports, with which
  the nodes of two hosts never found each other through the server (Fast DDS 2.14.5,
  bench/two_hosts.py). Data goes over UDP, so a lossy link stalls frames (docs/two_hosts.md).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="curiosity_discovery_server" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseAnnouncement>
            <sec>0</sec>
            <nanosec>300000000</nanosec>
          </leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
