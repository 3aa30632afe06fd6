<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10, loopback only, no multicast (tests; a machine without a network):
     discovery by unicast to 127.0.0.1, probing participant indices 0..MaxAutoParticipantIndex.
     Interoperates with loopback.fastdds.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
