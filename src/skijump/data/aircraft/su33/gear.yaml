title: "Su-33 landing gear legs (tricycle: a nose leg and a mirrored pair of main legs)"
notes: >
  Each leg names its unit (the strut and tyre of gear_<unit>.yaml in this folder), its role (main legs
  carry the holdback restraint and time the deck exit) and its side (centre on the centreline; pair: the
  legs right_<name> at +axle_y_m and left_<name> at -axle_y_m). The order is that of every gear record
  (the paper's i = 1, 2, 3: nose, right main, left main).
legs:
  - {name: nose, unit: nose, role: nose}
  - {name: main, unit: main, role: main, side: pair}
