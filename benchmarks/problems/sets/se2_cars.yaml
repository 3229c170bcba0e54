# SE(2) cars among random rectangles in the unit square: a Dubins car (forward only) and a Reeds-Shepp car
# (forward and reverse) in the same worlds (three seeds), turning radius 0.08.
name: se2_cars
runs: 50
time_limit: 2.0
seed: 2
planners: [BITstar2-mixed, BITstar2-adaptive, RRTConnect, BITstar, ABITstar, AITstar, InformedRRTstar, RRTstar, BFMT, EITstar, BLITstar, AORRTC]
problems:
  - {name: dubins_s1, kind: dubins_boxes, seed: 1, turning_radius: 0.08}
  - {name: reeds_shepp_s1, kind: reeds_shepp_boxes, seed: 1, turning_radius: 0.08}
  - {name: dubins_s2, kind: dubins_boxes, seed: 2, turning_radius: 0.08}
  - {name: reeds_shepp_s2, kind: reeds_shepp_boxes, seed: 2, turning_radius: 0.08}
  - {name: dubins_s3, kind: dubins_boxes, seed: 3, turning_radius: 0.08}
  - {name: reeds_shepp_s3, kind: reeds_shepp_boxes, seed: 3, turning_radius: 0.08}
