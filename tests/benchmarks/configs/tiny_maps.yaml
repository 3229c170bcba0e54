# The 3D-map part of the tiny sweep: the lab voxelized at 10 cm, a flying sphere under a table.
name: tiny_maps
time_limit: 0.5
runs: 2
seed: 7
planners: [BITstar2-mixed, RRTConnect]
problems:
  - name: lab_aerial_coarse
    kind: sim_world
    world: lab
    resolution: 0.1
    robot: "sphere:0.25"
    space: r3
    start: [9.0, 0.6, 1.5]
    goal: [2.5, 6.0, 0.4]
