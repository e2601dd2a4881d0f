# The thesis's multi-agent run (team-map1.yaml) with each robot mapping on its own log-odds
# occupancy grid (2.5 cm cells) and estimating with the EKF: three robots start at the `team`
# starts of map 1, explore for 2 minutes with the thesis explorer (prototype 2, lasers), share
# their obstacle points with the fusion node, plan on the merged map and follow their routes to
# the checkpoint. The evaluator also merges the three grids in the world frame (log-odds summed)
# and scores that team map: metrics.json team.map, coverage.csv rows "team",
# map_team_grid.pgm/yaml and plots/map_errors_team.png (docs/metrics.md).
name: team-map1-grid
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: thesis-webots, start: team, start_index: 0}
  - {name: r1, profile: thesis-webots, start: team, start_index: 1}
  - {name: r2, profile: thesis-webots, start: team, start_index: 2}
behaviour:
  mission:
    - {phase: explore, duration_s: 120}
    - {phase: share, duration_s: 60}
    - {phase: plan}
    - {phase: follow, duration_s: 420}
  goal: checkpoint
  explorer: {prototype: 2}
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, sensors: front5, every_steps: 10, grid_cell_m: 0.025}
  navigation: {controller: lqr}
