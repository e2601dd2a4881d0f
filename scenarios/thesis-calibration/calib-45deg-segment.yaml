# The thesis's first calibration run (s. 9.1.1, Figures 44-47, l.875): prototype 1 drives one
# straight segment at 45 deg with no obstacle in its way; "el error no es mayor del 0.012 %".
# The environment is Figure 52's as built in worlds/thesis-calibration.yaml (the figure is only
# an image); the segment runs from the open45 start towards the north-east corner and ends
# where ds_0 first reads less than the 100 cm minimum (l.886), which is one node.
name: calib-45deg-segment
world: ../../worlds/thesis-calibration.yaml
seed: 1
duration_s: 90
robots:
  - {name: r0, profile: thesis-webots-p1, start: open45}
behaviour:
  explorer: {prototype: 1}
  mapping: {sensors: front5, every_steps: 10}
