# One landing-gear leg: oleo-pneumatic strut (prismatic joint) and tyre.
string name               # the leg's name in the aircraft's gear.yaml (e.g. "nose", "right_main", "left_main")
float64 stroke            # strut compression from fully extended, m
float64 stroke_rate       # d(stroke)/dt, positive compressing, m/s
float64 tyre_deflection   # tyre compression against the local deck surface, m (>= 0)
float64 normal_force      # deck normal reaction N_i on the tyre (contact frame Di, along -z_Di), N
float64 friction_force    # deck friction f_i along x_Di (positive opposing forward rolling), N
float64 strut_force       # total strut force: air spring + oil + friction + limit forces, N
bool contact              # tyre touching the deck
