# Thesis section 9.3.1: obstacle points from ds_0, ds_1, ds_5 (Figure 87); prototype 2 with lasers from section 1,
# a full exploration (60 min). Only the sensors that make points differ between the four runs.
name: mapping-ds015
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots, start: section1}
behaviour:
  explorer: {prototype: 2}
  mapping: {sensors: ds015, every_steps: 10}
