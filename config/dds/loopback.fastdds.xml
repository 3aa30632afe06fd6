<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9, loopback only, no multicast (tests; a machine without a network): UDPv4 on
     127.0.0.1 only, no built-in transports (so no shared memory either), discovery by unicast
     to the initial peer 127.0.0.1 (participant ids 0..maxInitialPeersRange-1 are probed).
     Interoperates with loopback.cyclonedds.xml. 4 MiB socket buffers: see default.fastdds.xml. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vtt_udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>10</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="vtt_loopback" is_default_profile="true">
      <rtps>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <userTransports>
          <transport_id>vtt_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
