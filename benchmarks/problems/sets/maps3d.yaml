# 3D maps through the 3D-world layer (src/arcnav): OctoMap's real building map geb079.bt (installed by Debian's
# liboctomap-dev) with a sphere robot (R^3, distance-field engine) and a box robot (SE(3), FCL exact engine), and the
# simulator's lab and corridor (demos/sim) voxelized into fully known maps at 5 cm, with a ground robot (SE(2): a
# 0.5 x 0.4 x 0.8 m box whose body frame is 0.55 m up, so it spans 15-95 cm and cannot pass under the 75 cm table tops)
# and a flying sphere (R^3: over, or under, the tables). Unknown space counts as occupied.
name: maps3d
runs: 50
time_limit: 2.0
time_between_updates: 0.001
seed: 1
planners: [BITstar2-mixed, BITstar2-adaptive, RRTConnect, BITstar, ABITstar, AITstar, InformedRRTstar, RRTstar, BFMT, EITstar, BLITstar, AORRTC]
problems:
  # From a room north of the corridor to a room south of it, through two doors and past clutter in the corridor.
  - name: geb079_sphere
    kind: octomap
    map: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
    robot: "sphere:0.2"
    space: r3
    start: [1.6, 2.8, 1.0]
    goal: [16.6, -3.2, 1.0]
    time_limit: 2
  # The west end of the corridor to the same southern room, turned by 90 degrees; FCL checks the box itself.
  - name: geb079_box
    kind: octomap
    map: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
    robot: "box:0.4,0.25,0.2"
    space: se3
    engine: exact
    start: [-5.4, -0.8, 1.0, 0, 0, 0, 1]
    goal: [16.6, -3.2, 1.0, 0, 0, 0.7071068, 0.7071068]
    time_limit: 2
  # The lab's south-west corner to its north-east corner, around the tables (a 2D slice at sensor height would let
  # the robot under them).
  - name: lab_ground
    kind: sim_world
    world: lab
    robot: "box:0.5,0.4,0.8"
    space: se2
    height: 0.55
    start: [1.5, 1.5, 0.0]
    goal: [9.0, 7.2, 3.14159265]
    time_limit: 1
  # A flying sphere from high in the south-east corner, behind the pillar, down under table_a (between its legs,
  # below its 75 cm top): the end of the path is 3D.
  - name: lab_aerial
    kind: sim_world
    world: lab
    robot: "sphere:0.25"
    space: r3
    start: [9.0, 0.6, 1.5]
    goal: [2.5, 6.0, 0.4]
    time_limit: 1
  # The length of the corridor past a cabinet, a bench and a pillar.
  - name: corridor_ground
    kind: sim_world
    world: corridor
    robot: "box:0.5,0.4,0.8"
    space: se2
    height: 0.55
    start: [1.0, 1.0, 0.0]
    goal: [19.0, 1.0, 0.0]
    time_limit: 1
