# The launch officer's command. header.stamp: the sim time it applies from.
std_msgs/Header header
uint64 step                          # macro step index k
uint8 ACTION_NONE=0                  # no decision yet
uint8 ACTION_LAUNCH=1                # release the holdback
uint8 ACTION_HOLD=2                  # keep holding (waiting for a better deck)
uint8 ACTION_ABORT=3                 # abort the launch (throttle back, stay restrained)
uint8 action
uint8 SOURCE_AUTOMATIC=0             # the LSO model
uint8 SOURCE_HUMAN=1                 # a person at the LSO console
uint8 source
string reason                        # free text: why (policy, gate that failed, operator)
builtin_interfaces/Time received     # wall-clock time a human command was received (zero if automatic)
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
