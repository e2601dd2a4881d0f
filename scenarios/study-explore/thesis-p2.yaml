# `swarmmap study explore` (docs/study-explore.md): the thesis explorer, prototype 2 (thesis 9.2:
# its reactive turn rules and emergency brake, unchanged), mapping on the log-odds occupancy grid
# so that its map is scored like the frontier explorer's. The study sets the world, the start,
# the profile (with its realistic motion model on), the seed, the time limit and the estimator;
# this file is also a scenario of its own (thesis map 1 from section 1, 600 s).
name: study-explore-thesis-p2
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 600
robots:
  - {name: r0, profile: thesis-webots, start: section1, motion_model: {enabled: true}}
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
  explorer: {kind: thesis, prototype: 2}
  estimation: {kind: ekf}
  mapping: {kind: occupancy_grid, grid_cell_m: 0.025}
