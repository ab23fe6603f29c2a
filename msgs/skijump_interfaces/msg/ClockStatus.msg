# Progress of the lockstep clock, published about once per wall second and at state changes.
uint8 STATE_WAITING=0                # waiting for participants to register
uint8 STATE_RUNNING=1
uint8 STATE_PAUSED=2
uint8 STATE_FINISHED=3
uint8 STATE_FAILED=4
uint8 state
uint64 step                          # last step completed
float64 sim_time                     # s
float64 wall_time                    # s since the first tick
float64 real_time_factor             # sim time / wall time over the run, -
string message                       # e.g. the error naming a participant that timed out
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
