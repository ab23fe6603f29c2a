# Air velocity (relative to the Earth) at a point, total and per airwake component
# (MIL-F-8785C 3.7.4 decomposition plus the bow up-gust). The aircraft's air-relative velocity is
# its inertial velocity minus `total`. A still atmosphere gives total = 0 (the wind over deck is
# then the ship's speed). header.frame_id: "world" (frame I) for every vector but total_carrier.
std_msgs/Header header
uint64 step                            # macro step index k
geometry_msgs/Point point              # where the wind is evaluated (aircraft c.m.), in I, m
geometry_msgs/Vector3 total            # total air velocity, in I, m/s
geometry_msgs/Vector3 total_carrier    # the same vector expressed in the carrier frame S, m/s
geometry_msgs/Vector3 natural          # natural (ambient) wind, in I, m/s
geometry_msgs/Vector3 free_air         # free-air turbulence (component 1), in I, m/s
geometry_msgs/Vector3 steady           # steady wake (component 2), in I, m/s
geometry_msgs/Vector3 periodic         # periodic wake tied to the carrier's pitch (component 3), in I, m/s
geometry_msgs/Vector3 random_wake      # random wake (component 4), in I, m/s
geometry_msgs/Vector3 bow_gust         # up-gust ahead of the ramp lip (model assumption), in I, m/s
float64 wind_over_deck                 # magnitude of the air velocity relative to the deck, m/s
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
