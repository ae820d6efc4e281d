<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS on loopback with multicast (the test namespace has only lo); without multicast it still
     matches, but after ~7 s instead of ~0.1 s. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true" />
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Internal>
      <SocketReceiveBufferSize min="4MB" />
    </Internal>
  </Domain>
</CycloneDDS>
