# The thesis's chapter 10.3 mission (return-to-start-s1.yaml) with sonars instead of lasers, on
# the robot's own log-odds occupancy grid: prototype 2 explores map 1 from section 1 for 10
# minutes, then plans back to its start on the grid and follows the route, replanning when the
# way is blocked. On the thesis point map the sonar's cones close the section-1 corridor and the
# return fails (5 of 5 seeds); the grid's cone model clears free space, and the navigator keeps
# to known-free space (navigation.avoid_unknown), so the route does not slip through gaps of the
# mapped walls into the unknown outside the arena. goal_reached in metrics.json: the true
# position ends within 0.2 m of the start. docs/mapping.md "The sonar return to start".
name: return-to-start-s1-sonar-grid
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 1200
robots:
  - {name: r0, profile: thesis-webots-sonar-hcsr04, start: section1}   # the HC-SR04 cone model
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
    - {phase: plan}
    - {phase: follow, duration_s: 600}
  goal: {at: start, radius: 0.2}
  explorer: {prototype: 2}
  mapping: {kind: occupancy_grid, sensors: front5, every_steps: 10}
  navigation: {controller: lqr, avoid_unknown: true}
