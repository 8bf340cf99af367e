<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's Fast DDS profile (ros2_ws/setup.bash exports FASTRTPS_DEFAULT_PROFILES_FILE to
  it unless set). Two settings:
  - LARGE_DATA builtin transports: discovery over UDP, data over shared memory between the
    processes of one host and over TCP between hosts. A frame (230 kB) over plain UDP is ~170
    IP fragments; on a link that loses 1 % of its packets most frames lose one and wait for the
    writer's next heartbeat; TCP repairs a loss in milliseconds (figures: docs/two_hosts.md). Set here (not only by FASTDDS_BUILTIN_TRANSPORTS) because
    with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST rmw_fastrtps replaces the transports that the
    environment variable asks for, but keeps those of the profile: static peers need it.
  - announcing every 0.3 s: a participant that joins sometimes misses the older participants'
    immediate reply and then waits for their next periodic announcement (3 s by default); this
    keeps discovery well under a second, which matters for the ros2 command, which has no
    daemon.
  Discovery stays on localhost unless the shell says otherwise: rmw_fastrtps applies
  ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS on top of this profile (checked by
  test/test_workspace.py's capture).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="curiosity_default" is_default_profile="true">
    <rtps>
      <builtinTransports>LARGE_DATA</builtinTransports>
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
