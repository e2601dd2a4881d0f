# Frontier exploration (issue 10 section 5) of thesis map 1 from section 1 with the
# pololu-3pi-plus profile, on the robot's own log-odds occupancy grid (2.5 cm cells), for at most
# 600 s, on the gyro + compass EKF; the explorer ends the phase with its reason (explored / time_up / stuck), then the robot
# plans back to its start on the grid and follows the route. metrics.json: robots[0].map
# (explored_fraction, map_accuracy, false_free_cells, t50_s, t90_s) and
# robots[0].exploration_end; coverage.csv over time; map_r0.pgm/yaml trinary.
name: explore-frontier-tof-map1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 900
robots:
  - {name: r0, profile: pololu-3pi-plus, start: section1}
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
    - {phase: plan}
    - {phase: follow, duration_s: 300}
  goal: {at: start, radius: 0.2}
  explorer:
    kind: frontier
    robot_radius_m: 0.085
    sensor_range_m: 1.2
    # The navigator follows the explorer's own routes (known-free, 0.085 m off walls) and a route
    # the ring finds blocked ahead fails and plugs the explorer's map there: thin walls the
    # cones' grazing rays clear no longer lure the robot through them (docs/exploration.md,
    # "The ToF ring": collisions 22 -> 2 over seeds 1-5).
    follow_route: 1
    retire_radius_m: 0.3       # retire frontier cells the cones cannot resolve
    # Frontiers whose goal could reveal under 0.05 m^2 are not worth the drive (docs/exploration.md,
    # "Measured": with it map 1 reached 0.9 in 4 of 5 seeds, was 3; maps 1-5 x 3 seeds mean 0.918,
    # was 0.856).
    min_gain: 0.05
    # The enclosed-unknown test (docs/exploration.md, "Enclosed unknown") is on (the default),
    # as for the lidar and the thesis lasers, since the cones' forward bound (docs/mapping.md):
    # maps 1-5 x seeds 1-3, motion model on, 10 of 15 runs end `explored` (2 with it off),
    # contacts 7 -> 2, T90 median 212 -> 191 s (docs/exploration.md, "Measured", 2026-12-17).
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  navigation: {controller: lqr, robot_radius_m: 0.07, cruise_wheel_speed_rad_s: 20}
