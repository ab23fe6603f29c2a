# Lockstep tick from the clock node (reliable, transient-local; /clock itself is best effort).
# A participant computes step `step` on receipt and answers with a StepAck.
uint64 step                          # macro step index k
builtin_interfaces/Time time         # sim time t_k = k * dt
float64 dt                           # macro step (exchange period), s
bool final                           # last tick of the run: finish, flush, acknowledge and exit
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
