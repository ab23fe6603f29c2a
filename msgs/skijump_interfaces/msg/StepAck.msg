# A participant's acknowledgement that it finished step `step` (published its outputs).
string participant                   # its registered name
uint64 step                          # the step acknowledged
