<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile of the lockstep clock node on a local run (skijump.nodes.clock sets
  FASTRTPS_DEFAULT_PROFILES_FILE here unless the caller already chose a profile, e.g. the network one).

  The clock's participant announces itself every 250 ms instead of Fast DDS's default 3 s. A program
  that joins during a run (./skijump clock status|pause|resume|step, a console) learns of a running
  participant at that participant's next announcement; with the default it waited up to 3 s (1.5 s
  on average) before it could see the clock's status or call its services; with 250 ms it answers
  in a fraction of a second. The cost: one small participant announcement (~300 bytes) every 250 ms.
  Everything else keeps the defaults (shared memory and UDP transports, lease duration 20 s).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="skijump_clock_participant" is_default_profile="true">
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
