# The thesis's second calibration run (s. 9.1.2, Figures 52-55, l.912): prototype 1 leaves the
# straight corridor of Figure 52 into the wider space and changes its heading there; "el error
# acumulado se mantiene por debajo del 0.25 %". Environment: worlds/thesis-calibration.yaml
# (built from l.906's description: the figure is only an image). Duration: not given in the
# text; 120 s covers the corridor and several turns in the open space.
name: calib-turns
world: ../../worlds/thesis-calibration.yaml
seed: 1
duration_s: 120
robots:
  - {name: r0, profile: thesis-webots-p1, start: corridor}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
