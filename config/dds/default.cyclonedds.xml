<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 defaults for vtt on one machine or a LAN: Cyclone's own choice of
     interface and multicast discovery (interoperates with default.fastdds.xml). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>default</AllowMulticast>
    </General>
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
