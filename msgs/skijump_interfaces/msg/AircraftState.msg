# State of the aircraft at header.stamp (sim time), relative to the carrier and to the inertial
# frame. header.frame_id: "carrier". Frames as in DeckState; B is the body frame (x forward,
# y right, z down, origin at the aircraft's centre of mass).
std_msgs/Header header
uint64 step                                  # macro step index k
uint8 PHASE_HOLDBACK=0
uint8 PHASE_DECK_RUN=1
uint8 PHASE_RAMP=2
uint8 PHASE_AIRBORNE=3
uint8 phase                                  # one of PHASE_*
geometry_msgs/Point position_carrier         # s_BS: c.m. relative to S, in S, m
geometry_msgs/Vector3 velocity_carrier       # d(s_BS)/dt seen from S, in S, m/s
geometry_msgs/Vector3 euler_carrier          # roll, pitch, yaw of B relative to S (z-y-x), rad
geometry_msgs/Point position_inertial        # c.m. in I, m
geometry_msgs/Vector3 velocity_inertial      # c.m. velocity relative to I, in I, m/s
geometry_msgs/Vector3 euler_inertial         # roll, pitch, yaw of B relative to I (z-y-x), rad
geometry_msgs/Vector3 angular_velocity       # omega_BI in B, rad/s
float64 airspeed                             # |velocity - wind| at the c.m., m/s
float64 alpha                                # angle of attack, rad
float64 beta                                 # sideslip angle, rad
float64 flight_path                          # inertial flight-path angle, climb positive, rad
float64 load_factor                          # normal load factor n_z (1 in level flight), -
float64 height_above_deck                    # lowest tyre above the deck surface below it (NaN past the bow), m
float64 height_above_sea                     # c.m. above the mean sea surface, m
bool ready                                   # trimmed at holdback and at full power: ready for launch
uint32 event_count                           # how many /aircraft/events messages carry this step
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
