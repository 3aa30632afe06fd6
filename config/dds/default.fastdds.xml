<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 participant defaults for vtt on one machine or a LAN: Fast DDS's own discovery
     (multicast SPDP, shared memory between local Fast DDS processes), plus
     - 4 MiB socket buffers: large samples (long tubes, marker arrays) from Cyclone were lost with
       the OS default (dds-facts.md), and a 10^5-box tube (12.8 MB) arrives ~2x faster than with
       1 MB. The kernel silently caps the request at net.core.rmem_max / wmem_max (Debian default
       212992 bytes): everything still arrives (reliable repairs), only slower; raise them with
       `sysctl -w net.core.rmem_max=4194304 net.core.wmem_max=4194304` (BENCHMARKS.md, Latency);
     - 10 initial announcements at 100 ms: discovery in ~0.2 s instead of up to ~3 s. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vtt_default" is_default_profile="true">
      <rtps>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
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
