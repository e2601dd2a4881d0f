# The thesis's multi-agent run (FACTS.md section 1.8): three robots start at the `team` starts
# of map 1 and explore for 2 minutes with the thesis explorer (prototype 2, lasers); each sends
# its obstacle points and start offset to the fusion node, which merges them and sends back the
# merged points and the checkpoint (a 0.6 m disc at (-0.57, 1.14)); each robot plans on the
# merged map and follows its route to the checkpoint. The radio reaches everywhere at once, as
# Webots's channel did; set team.radio to try range, loss and latency.
name: team-map1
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
  navigation: {controller: lqr}
