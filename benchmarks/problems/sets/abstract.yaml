# Abstract R^n problems (unit hypercube), n = 2, 4, 8, 16: random axis-aligned boxes (three seeds), a wall
# with a narrow gap, and start, goal and double enclosures (the problems that separate bidirectional from
# unidirectional planners). Time limits grow with the dimension. EITstar, BLITstar and AORRTC run only when
# the linked OMPL has them (skipped with a note on OMPL 1.5.2).
name: abstract
runs: 50
time_limit: 1.0
time_between_updates: 0.001
seed: 1
planners: [BITstar2-mixed, BITstar2-adaptive, RRTConnect, BITstar, ABITstar, AITstar, InformedRRTstar, RRTstar, BFMT, EITstar, BLITstar, AORRTC]
problems:
  - {name: boxes_r2_s1, kind: random_boxes, dimension: 2, seed: 1, time_limit: 1}
  - {name: boxes_r2_s2, kind: random_boxes, dimension: 2, seed: 2, time_limit: 1}
  - {name: boxes_r2_s3, kind: random_boxes, dimension: 2, seed: 3, time_limit: 1}
  - {name: wall_gap_r2, kind: wall_gap, dimension: 2, gap_width: 0.1, time_limit: 1}
  - {name: start_enclosure_r2, kind: start_enclosure, dimension: 2, time_limit: 1}
  - {name: goal_enclosure_r2, kind: goal_enclosure, dimension: 2, time_limit: 1}
  - {name: double_enclosure_r2, kind: double_enclosure, dimension: 2, time_limit: 1}
  - {name: boxes_r4_s1, kind: random_boxes, dimension: 4, seed: 1, time_limit: 2}
  - {name: boxes_r4_s2, kind: random_boxes, dimension: 4, seed: 2, time_limit: 2}
  - {name: boxes_r4_s3, kind: random_boxes, dimension: 4, seed: 3, time_limit: 2}
  - {name: wall_gap_r4, kind: wall_gap, dimension: 4, gap_width: 0.1, time_limit: 2}
  - {name: start_enclosure_r4, kind: start_enclosure, dimension: 4, time_limit: 2}
  - {name: goal_enclosure_r4, kind: goal_enclosure, dimension: 4, time_limit: 2}
  - {name: double_enclosure_r4, kind: double_enclosure, dimension: 4, time_limit: 2}
  - {name: boxes_r8_s1, kind: random_boxes, dimension: 8, seed: 1, time_limit: 5}
  - {name: boxes_r8_s2, kind: random_boxes, dimension: 8, seed: 2, time_limit: 5}
  - {name: boxes_r8_s3, kind: random_boxes, dimension: 8, seed: 3, time_limit: 5}
  - {name: wall_gap_r8, kind: wall_gap, dimension: 8, gap_width: 0.1, time_limit: 5}
  - {name: start_enclosure_r8, kind: start_enclosure, dimension: 8, time_limit: 5}
  - {name: goal_enclosure_r8, kind: goal_enclosure, dimension: 8, time_limit: 5}
  - {name: double_enclosure_r8, kind: double_enclosure, dimension: 8, time_limit: 5}
  - {name: boxes_r16_s1, kind: random_boxes, dimension: 16, seed: 1, time_limit: 10}
  - {name: boxes_r16_s2, kind: random_boxes, dimension: 16, seed: 2, time_limit: 10}
  - {name: boxes_r16_s3, kind: random_boxes, dimension: 16, seed: 3, time_limit: 10}
  - {name: wall_gap_r16, kind: wall_gap, dimension: 16, gap_width: 0.1, time_limit: 10}
  - {name: start_enclosure_r16, kind: start_enclosure, dimension: 16, time_limit: 10}
  - {name: goal_enclosure_r16, kind: goal_enclosure, dimension: 16, time_limit: 10}
  - {name: double_enclosure_r16, kind: double_enclosure, dimension: 16, time_limit: 10}
