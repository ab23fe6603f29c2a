<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile of skijump's network runs (`./skijump run ... --network` or with static peers):
  the launcher points FASTRTPS_DEFAULT_PROFILES_FILE here unless the caller already set it.
  See docs/multihost.md.

  1. UDPv4 only: no shared-memory transport, so nodes talk the same way whether their peer is on
     this machine, in a container or network namespace of it (which share /dev/shm but not the
     network), or on another machine.
  2. Reliable writers send a heartbeat every 20 ms instead of Fast DDS's default 3 s. The lockstep
     has one exchange outstanding at a time, so a datagram lost on the network (and with it the
     heartbeat piggybacked on it) stalls the whole run until the next periodic heartbeat lets the
     reader ask for a resend: with 3 s every lost datagram would cost ~1.5-3 s of wall time; with
     20 ms it costs ~10-20 ms. The cost is one small heartbeat per writer and 20 ms while it has
     unacknowledged samples (the run's writers are few: ~30 on 7 nodes).
  3. Readers answer heartbeats after 5 ms (default ~5 ms too, stated here to be explicit) and
     writers answer NACKs at once (default 5 ms), for the same reason.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skijump_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="skijump_network_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>skijump_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <data_writer profile_name="skijump_network_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>20000000</nanosec>
        </heartbeatPeriod>
        <nackResponseDelay>
          <sec>0</sec>
          <nanosec>0</nanosec>
        </nackResponseDelay>
      </times>
    </data_writer>

    <data_reader profile_name="skijump_network_reader" is_default_profile="true">
      <times>
        <heartbeatResponseDelay>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>
</dds>
