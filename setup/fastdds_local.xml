<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile of every skijump node and console on a local run (skijump.nodes.runtime.run_node sets
  FASTRTPS_DEFAULT_PROFILES_FILE here unless the caller already chose a profile, e.g. the network one).

  Each participant announces itself every 250 ms instead of Fast DDS's default 3 s.
  1. A run's nodes start within a second or two of each other; a participant that missed another's
     first announcements found it only at its next one, and the endpoints matched late: the run's
     first steps waited for them (measured on the default scenario: the first 1-2 s of simulated
     time ran at a real-time factor of 0.3-1.8 instead of ~2.5-3, in two of three runs). With 250 ms
     no run showed that stall.
  2. A program that joins during a run (./skijump clock status|pause|resume|step, a console) learns
     of a running participant at that participant's next announcement: with 250 ms it can see the
     clock's status and call its services within a fraction of a second.
  3. The consoles use this profile too (skijump.consoles.base.run_console): a node started after a
     console learns of it at the console's next announcement; until then the console's inputs do
     not reach it, and its reader (transient local, depth 1) then gets only the latest one.
  The cost: one small participant announcement (~300 bytes) per node every 250 ms. Everything else
  keeps the defaults (shared memory and UDP transports, lease duration 20 s).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="skijump_local_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
