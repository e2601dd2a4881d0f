# The team mission (issue 12, `make run`): three 3pi+ robots (ToF ring, the profile's realistic
# motion model) explore thesis map 1 together over the radio with DSCT (team.protocol: dsct,
# docs/team.md). Each explores on its own grid with the fused grid of its master overlaid; the
# master is killed halfway through the exploration, the robot with the next smallest id takes
# over and inherits the fused map; each robot's exploration ends when its view of the team map
# has no reachable frontier, and it plans back to its start on that map and drives there.
# metrics.json: `failures` (time to detect, time to elect, fused cells kept, the dead robot's
# area re-explored), `team.map` (the merged map's accuracy, T50, T90); events.jsonl: the
# failure and every protocol event.
name: team-dsct-mission-map1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: pololu-3pi-plus, start: team, start_index: 0}
  - {name: r1, profile: pololu-3pi-plus, start: team, start_index: 1}
  - {name: r2, profile: pololu-3pi-plus, start: team, start_index: 2}
behaviour:
  mission:
    - {phase: explore, duration_s: 420}
    - {phase: plan}
    - {phase: follow, duration_s: 180}
  goal: {at: start, radius: 0.2}
  explorer:
    kind: frontier
    robot_radius_m: 0.085
    sensor_range_m: 1.2
    follow_route: 1
    retire_radius_m: 0.3
    min_gain: 0.05
    # The mission's minimum frontier: twice robot_radius_m, the width the explorer's own routes
    # need. A shorter frontier is an opening the robot cannot drive into, mostly a gap a ring
    # of six 25-degree cones leaves between its beams; it must not keep the mission alive.
    min_frontier_length_m: 0.17
    # Off for the team (docs/exploration.md, "Enclosed unknown"). On, with the cone model's
    # forward bound, this mission had fewer contacts (seeds 1-3: 1 against 9 episodes) at the
    # same T90, but `study team` (which starts from this file) on map 1 then ended `explored`
    # with the merged map at 0.79 in 2 of 4 team runs: section 1-3's unknown was taken as
    # enclosed. Off, all reach T90.
    enclosed_test: 0
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  navigation: {controller: lqr, robot_radius_m: 0.07, cruise_wheel_speed_rad_s: 20}
team:
  protocol: dsct
  dsct: {heartbeat_period_s: 0.5, missed_heartbeats: 3, join_retry_s: 1}
  # The master allocates frontiers (docs/team.md, "Coordinated exploration").
  coordination: {enabled: true, period_s: 1, stale_after_s: 3, targets_per_robot: 3}
  failures:
    master_killed: {at_s: 60}
