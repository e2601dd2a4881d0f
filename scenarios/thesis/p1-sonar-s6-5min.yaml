# Thesis chapter 9, FACTS.md section 5: prototype 1, sonar sensors, start in section 6, 5 min.
# The thesis reports: sections entered 2 (6, 7); max accumulated error > 20 % (collision with a box corner).
name: p1-sonar-s6-5min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 300
robots:
  - {name: r0, profile: thesis-webots-p1-sonar, start: section6}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
