<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 for in-process tests that must hear nobody: loopback, no multicast, no
     peers and no participant index (ephemeral ports that no other participant probes), so no
     other process on the same domain id is discovered and its proxies never show up in this
     process's heap (cyclonedds_heap_test.cpp). Readers and writers of this process still match
     and deliver locally. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
