<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 defaults for vtt on one machine or a LAN: Cyclone's own choice of
     interface and multicast discovery (interoperates with default.fastdds.xml). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>default</AllowMulticast>
    </General>
    <Sizing>
      <!-- Cyclone's in-process receive buffer (not the socket's): each receive thread appends the
           datagrams still in use when it is done with them (here the builtin liveliness
           messages, ~2.3/s) and its pages become resident as they are first written. With
           Cyclone's 1 MiB the tracker's RSS grew ~1 kB/s and fell back only when a buffer was
           replaced (~15 min; bounded, not a leak); with 192 KiB (the 128 KiB receive chunk plus
           64 KiB) it grew ~170 kB and was flat after ~3 min. 10^5-box tubes: same delivery
           time, peak RSS within 1 MB of the 1 MiB figure (97-99 MB). -->
      <ReceiveBufferSize>192KiB</ReceiveBufferSize>
    </Sizing>
    <Internal>
      <!-- Ask for a 4 MiB receive buffer, accept what the kernel grants (min="default"): the
           kernel caps the request at net.core.rmem_max (Debian default 212992 bytes), and an
           explicit min above the granted size makes Cyclone refuse to create the domain.
           A 10^5-box tube (12.8 MB) from Fast DDS arrives intact either way (reliable repairs
           dropped fragments), but ~2x slower with 212992-byte buffers (BENCHMARKS.md, Latency). -->
      <SocketReceiveBufferSize min="default" max="4MiB"/>
    </Internal>
  </Domain>
</CycloneDDS>
