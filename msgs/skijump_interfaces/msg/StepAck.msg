# A participant's acknowledgement that it finished step `step` (published its outputs).
string participant                   # its registered name
uint64 step                          # the step acknowledged
bool end_run                         # ask the clock to make the next tick the final one (e.g. the aircraft hit the sea)
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
