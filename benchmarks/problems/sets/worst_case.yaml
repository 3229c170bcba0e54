# One instance of every class of problem the project measures 2BIT* on, for arcnav_first_solution (time to the first
# solution, doc/benchmarks.md "Worst cases"): a narrow gap between open halves, start/goal/double enclosures, random
# boxes in R^4 and R^8, thin corridors along the hypercube's edges (R^6 width 0.1, R^8 width 0.15) and planar
# kinematic chains (10 links in the demo's channel, 20 links with half-width 0.30). OMPL.app's rigid bodies among
# meshes are their own .cfg files.
name: worst_case
runs: 6
time_limit: 1.0
seed: 1
planners: [BITstar2, RRTConnect, BITstar, AORRTC, EITstar]
problems:
  - {name: wall_gap_r4, kind: wall_gap, dimension: 4, gap_width: 0.1, time_limit: 1}
  - {name: start_enclosure_r4, kind: start_enclosure, dimension: 4, time_limit: 1}
  - {name: goal_enclosure_r4, kind: goal_enclosure, dimension: 4, time_limit: 1}
  - {name: double_enclosure_r4, kind: double_enclosure, dimension: 4, time_limit: 1}
  - {name: boxes_r4_s1, kind: random_boxes, dimension: 4, seed: 1, time_limit: 1}
  - {name: boxes_r8_s1, kind: random_boxes, dimension: 8, seed: 1, time_limit: 2}
  - {name: corridor_r6_w10, kind: hypercube_corridor, dimension: 6, width: 0.1, time_limit: 5}
  - {name: corridor_r8_w15, kind: hypercube_corridor, dimension: 8, width: 0.15, time_limit: 5}
  - {name: chain_10_horn, kind: kinematic_chain, links: 10, time_limit: 5}
  - {name: chain_20_g30, kind: kinematic_chain, links: 20, gap: 0.30, time_limit: 5}
