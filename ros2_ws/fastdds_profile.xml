<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's Fast DDS profile (ros2_ws/setup.bash exports FASTRTPS_DEFAULT_PROFILES_FILE to
  it unless set). A participant that joins sometimes misses the older participants' immediate
  reply and then waits for their next periodic announcement (every 3 s by default); announcing
  every 0.3 s keeps discovery well under a second, which matters for the ros2 command, which has
  no daemon. Discovery stays on localhost: rmw_fastrtps applies ROS_AUTOMATIC_DISCOVERY_RANGE
  and ROS_STATIC_PEERS on top of this profile (checked by test/test_workspace.py's capture).
  Fast DDS's default transports (shared memory on one host, UDP to others): setup.bash exports
  ros2_ws/fastdds_profile_large_data.xml instead when discovery reaches other hosts by static
  peers or SUBNET, and keeps this one with a discovery server (docs/two_hosts.md).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="curiosity_default" is_default_profile="true">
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
