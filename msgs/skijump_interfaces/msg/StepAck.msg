# A participant's acknowledgement that it finished step `step` (published its outputs).
string participant                   # its registered name
uint64 step                          # the step acknowledged
bool end_run                         # ask the clock to make the next tick the final one (e.g. the aircraft hit the sea)
