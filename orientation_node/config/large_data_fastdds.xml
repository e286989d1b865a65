<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Opt-in Fast DDS (2.14, rmw_fastrtps_cpp of ROS 2 Jazzy) profile for large answers:
  ~/rotate_cloud with about 1 000 000 points (12-16 MB per cloud) and large
  ~/rotate_points calls. Never applied by default. Enable it for the node and for the
  processes that send or receive the large data, before they start:

    export FASTRTPS_DEFAULT_PROFILES_FILE=<install>/share/orientation_node/config/large_data_fastdds.xml

  What it changes against Fast DDS's built-in transports (shared memory with a
  512 KiB segment, plus UDPv4): the shared-memory segment each participant writes
  into is 32 MiB, so a whole 1 000 000-point answer (and its request) fits into it
  at once instead of being written 512 KiB at a time, waiting for readers to free
  buffers. UDPv4 stays for peers on other hosts (and for processes without shared
  memory). The segment is a file in /dev/shm per participant, and Fast DDS
  touches all of it at start: every process started with this profile holds 32 MiB
  more shared memory (check `df -h /dev/shm`; Docker's default of 64 MB holds one
  such process: give the container more, the shm-size option of docker run). Measured figures: docs/benchmarks.md, "Large requests".
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>orientation_large_shm</transport_id>
        <type>SHM</type>
        <!-- 32 MiB: a 1 000 000-point cloud at point_step 16 is 16 MB; 64 MiB measured
             no faster (docs/benchmarks.md) and costs twice the memory per process -->
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>orientation_large_udp4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="orientation_node_large_data" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>orientation_large_shm</transport_id>
          <transport_id>orientation_large_udp4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
