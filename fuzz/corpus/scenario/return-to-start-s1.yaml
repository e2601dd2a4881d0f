# The thesis's chapter 10.3 as a mission: one robot (prototype 2, lasers) explores map 1 from
# section 1 for 10 minutes, builds the workspace from its own estimated map, plans back to its
# start and follows the route there, replanning when the way is blocked. goal_reached in
# metrics.json: the true position ends within 0.2 m of the start.
name: return-to-start-s1
world: ../worlds/thesis-map1.yaml
seed: 1
duration_s: 1200
robots:
  - {name: r0, profile: thesis-webots, start: section1}
behaviour:
  mission:
    - {phase: explore, duration_s: 600}
    - {phase: plan}
    - {phase: follow, duration_s: 600}
  goal: {at: start, radius: 0.2}
  explorer: {prototype: 2}
  mapping: {sensors: front5, every_steps: 10}
  navigation: {controller: lqr}
