<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 participant defaults for vtt on one machine or a LAN: Fast DDS's own discovery
     (multicast SPDP, shared memory between local Fast DDS processes), plus
     - 1 MB socket buffers: large samples (long tubes, marker arrays) from Cyclone were lost with
       the OS default (dds-facts.md);
     - 10 initial announcements at 100 ms: discovery in ~0.2 s instead of up to ~3 s. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vtt_default" is_default_profile="true">
      <rtps>
        <listenSocketBufferSize>1048576</listenSocketBufferSize>
        <sendSocketBufferSize>1048576</sendSocketBufferSize>
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
