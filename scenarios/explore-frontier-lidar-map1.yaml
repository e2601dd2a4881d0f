# Frontier exploration (issue 10 section 5) of thesis map 1 from section 1 with the
# pololu-3pi-plus-lidar profile, on the robot's own log-odds occupancy grid (2.5 cm cells), for at most
# 300 s, on the gyro + compass EKF; the explorer ends the phase with its reason (explored / time_up / stuck), then the robot
# plans back to its start on the grid and follows the route. metrics.json: robots[0].map
# (explored_fraction, map_accuracy, false_free_cells, t50_s, t90_s) and
# robots[0].exploration_end; coverage.csv over time; map_r0.pgm/yaml trinary.
name: explore-frontier-lidar-map1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: pololu-3pi-plus-lidar, start: section1}
behaviour:
  mission:
    - {phase: explore, duration_s: 300}
    - {phase: plan}
    - {phase: follow, duration_s: 300}
  goal: {at: start, radius: 0.2}
  explorer:
    kind: frontier
    robot_radius_m: 0.1        # the body's 0.0485 m plus 5 cm: goals and routes keep off walls
    sensor_range_m: 3.0
    retire_radius_m: 0.3       # retire frontier cells the lidar cannot resolve (docs/exploration.md)
    # A frontier whose goal could reveal under 0.05 m^2 of unknown (80 cells) is not worth the
    # drive; only such left, the run ends `explored` (docs/exploration.md, "The choice").
    min_gain: 0.05
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  # Turn on the spot when the route lies more than 1.6 rad off the heading, instead of the LQR
  # follower's reversing arc: in simple_rooms every seed backed into a mapped box that way
  # (docs/study-explore.md, "Collisions: why, and the fix": 3 episodes -> 0 over the full study).
  navigation: {controller: lqr, robot_radius_m: 0.075, cruise_wheel_speed_rad_s: 20,
               rotate_in_place_rad: 1.6}
