# The lockstep backbone alone: the clock and two probe participants, no physics.
# ./skijump run scenarios/lockstep_demo.yaml --out /tmp/demo  (probe logs: /tmp/demo/probe_*.jsonl)
name: lockstep_demo
description: Two probe participants in lockstep with the clock for 10 s of sim time.
seed: 1
sim:
  dt_s: 0.01
  end_time_s: 10.0
clock:
  mode: asap
  timeout_s: 10.0
nodes:
  - {name: probe_1, kind: probe}
  - {name: probe_2, kind: probe}
