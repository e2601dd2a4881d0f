# The thesis explorer, prototype 2, in the 1 m box (box-1m.yaml): it dithers at its first node.
name: dithering-box-1m-p2
world: box-1m.yaml
seed: 1
duration_s: 130
robots:
  - {name: r0, profile: thesis-webots, start: corner}
behaviour:
  explorer: {prototype: 2}
