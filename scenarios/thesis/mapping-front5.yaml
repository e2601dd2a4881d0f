# Thesis section 9.3.1: obstacle points from all five front sensors (best); prototype 2 with lasers from section 1,
# a full exploration (60 min). Only the sensors that make points differ between the four runs.
name: mapping-front5
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots, start: section1}
behaviour:
  explorer: {prototype: 2}
  mapping: {sensors: front5, every_steps: 10}
