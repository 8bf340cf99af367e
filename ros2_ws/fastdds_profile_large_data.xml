<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's Fast DDS profile for a graph across hosts (ros2_ws/setup.bash exports
  FASTRTPS_DEFAULT_PROFILES_FILE to it, unless set, when discovery reaches beyond this host by
  static peers, SUBNET or a TCP discovery server; on one host it exports
  ros2_ws/fastdds_profile.xml). Two settings:
  - LARGE_DATA builtin transports: discovery over UDP, data over shared memory between the
    processes of one host and over TCP between hosts. A frame (230 kB) over plain UDP is ~170
    IP fragments; on a link that loses 1 % of its packets most frames lose one and wait for the
    writer's next heartbeat; TCP repairs a loss in milliseconds (docs/two_hosts.md). Set here
    (not only by FASTDDS_BUILTIN_TRANSPORTS) because with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
    rmw_fastrtps replaces the transports that the environment variable asks for, but keeps
    those of the profile: static peers need it. Not on one host: there its TCP transport now
    and then kept a process from exiting after its work (Fast DDS 2.14.5, make test), and with
    a UDP discovery server the nodes of two hosts never found each other.
  - announcing every 0.3 s, as ros2_ws/fastdds_profile.xml does.
  rmw_fastrtps applies ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS on top of this profile.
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
