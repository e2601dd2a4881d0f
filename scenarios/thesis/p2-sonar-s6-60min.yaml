# Thesis chapter 9, FACTS.md section 5: prototype 2, sonar sensors, start in section 6, 60 min.
# The thesis reports: sections entered 6, 7 only; max accumulated error > 250 % (repeated collisions).
name: p2-sonar-s6-60min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots-sonar, start: section6}
behaviour:
  explorer: {prototype: 2}
  mapping: {sensors: front5, every_steps: 10}
