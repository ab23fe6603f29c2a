# The three gear legs at header.stamp (sim time); header.frame_id: "body".
std_msgs/Header header
uint64 step                  # macro step index k
GearLeg[3] legs              # nose, right main, left main (the paper's i = 1, 2, 3)
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
