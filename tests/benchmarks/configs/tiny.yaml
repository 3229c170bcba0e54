# The tiny sweep the tests run: two problems, three planners, a few runs, a short time limit.
name: tiny
time_limit: 0.2
runs: 3
seed: 7
planners: [BITstar2-mixed, RRTConnect, BITstar]
problems:
  - name: boxes_r2_s1
    kind: random_boxes
    dimension: 2
    seed: 1
  - name: start_enclosure_r2
    kind: start_enclosure
    dimension: 2
