# Pilot controls, normalized as in JSBSim and FlightGear. header.stamp: sim time they apply from.
std_msgs/Header header
uint64 step                          # macro step index k (0 for consoles, which are not in lockstep)
float64 stick_pitch                  # -1..1, +1 full aft stick (nose up)
float64 stick_roll                   # -1..1, +1 full right
float64 throttle                     # 0..1, 1 = full afterburner
uint8 SOURCE_AUTOMATIC=0             # the pilot model
uint8 SOURCE_HUMAN=1                 # a person at the pilot console
uint8 source
builtin_interfaces/Time received     # wall-clock time a human input was received (zero if automatic)
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
