# Thesis chapter 9, FACTS.md section 5: prototype 1, laser sensors, start in section 6, 5 min.
# The thesis reports: sections entered 4 (6, 5, 8, 9); max accumulated error < 1.4 %.
name: p1-laser-s6-5min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 300
robots:
  - {name: r0, profile: thesis-webots-p1, start: section6}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
