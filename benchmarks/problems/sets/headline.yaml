# The sweep behind doc/benchmarks.md's results: a cross-section of abstract.yaml (every kind of abstract problem in
# R^4, random boxes in R^2, R^8 and R^16, the double enclosure in R^8), sized to run in about an hour on two cores.
# The whole abstract set (abstract.yaml) is about 16 CPU-hours; the 3D maps are maps3d.yaml.
name: headline
runs: 50
time_limit: 1.0
time_between_updates: 0.001
seed: 1
planners: [BITstar2-mixed, BITstar2-adaptive, RRTConnect, BITstar, ABITstar, AITstar, InformedRRTstar, RRTstar, BFMT, EITstar, BLITstar, AORRTC]
problems:
  - {name: boxes_r2_s1, kind: random_boxes, dimension: 2, seed: 1, time_limit: 0.5}
  - {name: boxes_r4_s1, kind: random_boxes, dimension: 4, seed: 1, time_limit: 1}
  - {name: wall_gap_r4, kind: wall_gap, dimension: 4, gap_width: 0.1, time_limit: 1}
  - {name: start_enclosure_r4, kind: start_enclosure, dimension: 4, time_limit: 1}
  - {name: goal_enclosure_r4, kind: goal_enclosure, dimension: 4, time_limit: 1}
  - {name: double_enclosure_r4, kind: double_enclosure, dimension: 4, time_limit: 1}
  - {name: boxes_r8_s1, kind: random_boxes, dimension: 8, seed: 1, time_limit: 2}
  - {name: double_enclosure_r8, kind: double_enclosure, dimension: 8, time_limit: 2}
  - {name: boxes_r16_s1, kind: random_boxes, dimension: 16, seed: 1, time_limit: 2}
