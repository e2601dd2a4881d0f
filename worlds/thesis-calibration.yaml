# The environment of the thesis's calibration runs (s. 9.1.1-9.1.2, l.875 and l.912): Figure 52,
# "un tramo inicial en línea recta, seguido por un espacio más amplio" (l.906). Figure 52 is only
# an image in the seed text; this world is built from that sentence, not digitised: the .wbt's
# 5 m RectangleArena (wall 0.1 m), a straight corridor 0.6 m wide and 2 m long along its west
# side, opening into the rest of the arena. Frame: x east, y north, metres, origin at the centre.
name: thesis-calibration
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "corridor-east", center: [-1.86, -1.5], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
sections:
  - {name: "corridor", rect: [-2.5, -2.5, -1.9, -0.5]}
  - {name: "open", rect: [-2.5, -0.5, 2.5, 2.5]}
  - {name: "east", rect: [-1.82, -2.5, 2.5, -0.5]}
starts:
  corridor: [-2.2, -2.2, 1.5708]
  open45: [-1.4, -2.1, 0.785398]
