# `swarmmap study explore` (docs/study-explore.md): the frontier explorer on the thesis robot
# (thesis-webots: six single-ray lasers of 2 m, 0.078 m body, 10 rad/s wheels), with its
# realistic motion model on. The 3pi+ profiles use scenarios/explore-frontier-{tof,lidar}-map1.yaml
# as their templates; this file is the same set-up for the thesis robot: the explorer's
# robot_radius_m and the navigation's clearance grown by the bodies' difference (0.078 - 0.0485 m)
# over the 3pi+'s, and the gain's sensor range the lasers' 2 m. The study sets the world, start,
# seed, time limit and estimator; alone, this is thesis map 1 from section 1 for 600 s.
name: study-explore-frontier-thesis-webots
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: thesis-webots, start: section1, motion_model: {enabled: true}}
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
  explorer:
    kind: frontier
    robot_radius_m: 0.115
    sensor_range_m: 2.0
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  # Turn on the spot when the route lies behind (more than 1.6 rad off the heading): the LQR
  # follower met such a route (a new goal behind the robot that had just reached a frontier) with
  # a reversing arc, and the thesis robot's one rear laser does not see the wall its back swings
  # into; 22 of the 26 contact episodes of the full study's thesis-robot frontier runs were such
  # arcs (docs/study-explore.md, "Collisions: why, and the fix").
  navigation: {controller: lqr, robot_radius_m: 0.1, rotate_in_place_rad: 1.6}
