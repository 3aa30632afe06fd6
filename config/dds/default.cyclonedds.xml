<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 defaults for vtt on one machine or a LAN: Cyclone's own choice of
     interface and multicast discovery (interoperates with default.fastdds.xml). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>default</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>
