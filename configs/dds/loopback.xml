<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS on the loopback interface only: no multicast, unicast
     discovery to 127.0.0.1. For tests, CI and one-machine use:
       export CYCLONEDDS_URI=file://$PWD/configs/dds/loopback.xml
     ParticipantIndex auto gives each participant its own port pair, and the
     peer list then probes indices 0..MaxAutoParticipantIndex on 127.0.0.1:
     without it, peers on one host never match. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1" />
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
