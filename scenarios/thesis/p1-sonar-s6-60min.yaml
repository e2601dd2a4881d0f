# Thesis chapter 9, FACTS.md section 5: prototype 1, sonar sensors, start in section 6, 60 min.
# The thesis reports: sections entered 2; max accumulated error > 160 % (repeated collisions).
name: p1-sonar-s6-60min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots-p1-sonar, start: section6}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
