# OMPL's own demo benchmarks as the project's problems (doc/benchmarks.md, "OMPL's demo benchmarks"): a planar
# kinematic chain of 10 and 20 links on its own state space (workspace metric, wrapping joints) to be folded into a
# narrow horn-shaped channel (after demos/KinematicChainBenchmark.cpp; 10 links: the demo's channel half-width
# log(N) / N = 0.23 and 0.17; 20 links: 0.30 and 0.22, since at the demo's 0.15 no planner here solved it in 5 s),
# and a thin tube along edges of the unit hypercube in R^6 and R^8 (after demos/HypercubeBenchmark.cpp; the demo's
# half-width 0.1 and a wider 0.15). Planners of newer OMPL releases (EIT*, AORRTC, BLIT*) are skipped where the
# linked OMPL lacks them. 6 runs: the two OMPL builds' sweeps fit about 70 minutes of one core; raise it for more.
name: ompl_demos
runs: 6
time_limit: 5.0
time_between_updates: 0.001
seed: 1
planners: [BITstar2, BITstar2-adaptive, RRTConnect, BITstar, ABITstar, AITstar, BFMT, EITstar, AORRTC, BLITstar]
problems:
  - {name: chain_10_horn, kind: kinematic_chain, links: 10}
  - {name: chain_10_g17, kind: kinematic_chain, links: 10, gap: 0.17}
  - {name: chain_20_g30, kind: kinematic_chain, links: 20, gap: 0.30}
  - {name: chain_20_g22, kind: kinematic_chain, links: 20, gap: 0.22}
  - {name: corridor_r6_w10, kind: hypercube_corridor, dimension: 6, width: 0.1}
  - {name: corridor_r6_w15, kind: hypercube_corridor, dimension: 6, width: 0.15}
  - {name: corridor_r8_w10, kind: hypercube_corridor, dimension: 8, width: 0.1}
  - {name: corridor_r8_w15, kind: hypercube_corridor, dimension: 8, width: 0.15}
