# Thesis chapter 9, FACTS.md section 5: prototype 1, sonar sensors, start in section 1, 60 min.
# The thesis reports: sections entered 3 (stuck looping in 3); max accumulated error < 0.25 %.
name: p1-sonar-s1-60min
world: ../../worlds/thesis-map1.yaml
seed: 1
duration_s: 3600
robots:
  - {name: r0, profile: thesis-webots-p1-sonar, start: section1}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
