# A takeoff event. header.stamp: sim time of the event.
std_msgs/Header header
uint64 step          # macro step index of the aircraft state published with it
string kind          # release, ramp_entry, ramp_exit, lowest_point, max_aoa, touchdown, end
float64 value        # the event's figure (e.g. lowest height above the sea in m, max AoA in rad), NaN if none
string detail        # free text
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
