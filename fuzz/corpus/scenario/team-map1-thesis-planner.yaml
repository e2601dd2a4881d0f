# The team run of team-map1.yaml with the thesis's own route generation and following
# (FACTS.md 1.6 and 1.7): 0.1 m cells, 4-connected Dijkstra, the start shift, no inflation (the
# route may graze walls), no smoothing, and the thesis's turn-then-drive PID. Kept to compare
# with the default (A* on 2.5 cm cells inflated by the robot radius, smoothed, LQR): routes that
# hug walls make robots brush them and block each other at the checkpoint more often.
name: team-map1-thesis-planner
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
  mapping: {sensors: front5, every_steps: 10}
  navigation:
    controller: thesis_pid
    algorithm: dijkstra
    connectivity: 4
    cell_m: 0.1
    thesis_start_shift: true
    robot_radius_m: 0.0
    inflation_radius_m: 0.0
    smooth: false
