# Thesis chapter 9, FACTS.md section 5: prototype 1, laser sensors, start in section 1, 5 min.
# The thesis reports: sections entered 8 of 9 (all but 7); max accumulated error < 1 %.
name: p1-laser-s1-5min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 300
robots:
  - {name: r0, profile: thesis-webots-p1, start: section1}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
