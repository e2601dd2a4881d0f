# Thesis chapter 9, FACTS.md section 5: prototype 2, laser sensors, start in section 6, 60 min.
# The thesis reports: sections entered 5 (6, 7, 5, 8, 9); max accumulated error < 1.75 %.
name: p2-laser-s6-60min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots, start: section6}
behaviour:
  explorer: {prototype: 2}
  mapping: {sensors: front5, every_steps: 10}
