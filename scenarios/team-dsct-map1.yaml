# Three 3pi+ robots (ToF ring, realistic motion model) explore thesis map 1 with the frontier
# explorer, each on its own log-odds grid with the fused grid overlaid (its team view,
# docs/team.md), and run the DSCT protocol in their brains over the
# radio (team.protocol: dsct, docs/team.md): the star forms by election (smallest id), members
# send their grids to the master as deltas, the master fuses them at the known start offsets and
# sends the fused grid back. The protocol's events (team_BecameMaster, team_Joined,
# team_MemberJoined, ...) are in events.jsonl, the radio's and the decoders' counters in
# metrics.json. Failures (team.failures: robot_dies, master_killed, radio_degraded, partition)
# are set by the tests with --set; scenarios/team-dsct-mission-map1.yaml kills the master.
name: team-dsct-map1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 120
robots:
  - {name: r0, profile: pololu-3pi-plus, start: team, start_index: 0}
  - {name: r1, profile: pololu-3pi-plus, start: team, start_index: 1}
  - {name: r2, profile: pololu-3pi-plus, start: team, start_index: 2}
behaviour:
  mission:
    - {phase: explore, duration_s: 120}
  explorer:
    kind: frontier
    robot_radius_m: 0.085
    sensor_range_m: 1.2
    follow_route: 1
    retire_radius_m: 0.3
    # Off for the ToF ring, as in explore-frontier-tof-map1.yaml (docs/exploration.md, "Enclosed
    # unknown"): on, the team mission's (team-dsct-mission-map1.yaml) merged-map T90 was 140 s against 54 s.
    enclosed_test: 0
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
  navigation: {controller: lqr, robot_radius_m: 0.07, cruise_wheel_speed_rad_s: 20}
team:
  protocol: dsct
  dsct: {heartbeat_period_s: 0.5, missed_heartbeats: 3, join_retry_s: 1}
