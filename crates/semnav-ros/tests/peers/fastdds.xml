<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile for receivers of large maps: the default 208 KB socket buffers lose a 1 MB
     OccupancyGrid from RustDDS (which has no send-side flow control); 4 MiB buffers do not. The same
     profile (FASTDDS_DEFAULT_PROFILES_FILE) is what an RViz or Nav2 host next to semnav needs. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_4mib</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="semnav_large_maps" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>udp_4mib</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
