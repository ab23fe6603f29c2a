# The gear legs at header.stamp (sim time); header.frame_id: "body".
std_msgs/Header header
uint64 step                  # macro step index k
GearLeg[] legs               # in the aircraft's leg order (its gear.yaml; the Su-33's: nose, right_main, left_main)
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
