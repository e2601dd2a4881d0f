# Frontier exploration of thesis map 1 from section 1 with the pololu-3pi-plus-lidar profile and
# its realistic wheels (motion_model on in the profile), localised by graph SLAM on the RPLidar A1
# (behaviour.estimation.kind slam: the same GraphSlam as `swarmmap replay`, fed scan by scan in
# the agent's step; docs/slam.md "SLAM in the brain"). The robot's log-odds grid (2.5 cm cells),
# which the explorer and the route planner use, is built from the SLAM keyframes at their
# corrected poses and rebuilt when the graph moves them. Up to 600 s of exploring, then back to
# the start. metrics.json: robots[0].ate_rmse_m, robots[0].map (map_accuracy, explored_fraction).
# The EKF twin for comparison: the same file with --set behaviour.estimation.kind=ekf.
name: explore-frontier-lidar-slam-map1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: pololu-3pi-plus-lidar, start: section1}
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
    - {phase: plan}
    - {phase: follow, duration_s: 300}
  goal: {at: start, radius: 0.2}
  explorer:
    kind: frontier
    robot_radius_m: 0.1        # the body's 0.0485 m plus 5 cm: goals and routes keep off walls
    sensor_range_m: 3.0
    retire_radius_m: 0.3       # retire frontier cells the lidar cannot resolve (docs/exploration.md)
  estimation: {kind: slam}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  navigation: {controller: lqr, robot_radius_m: 0.075, cruise_wheel_speed_rad_s: 20}
