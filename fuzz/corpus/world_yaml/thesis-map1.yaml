# Thesis map 1, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.
# Frame: x east, y north, metres, radians, origin at the arena centre.
name: thesis-map1
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "wall(0)", center: [0.58, -1.09], yaw: 0.0, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(1)", center: [-2.13, -0.49999], yaw: 1.5708, length: 4.0, thickness: 0.08, height: 0.1}
  - {name: "wall(2)", center: [-1.09, 1.46], yaw: 0.0, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(3)", center: [-0.03, -2.32], yaw: 0.0, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(4)", center: [-0.130006, 0.49001], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(5)", center: [0.33, -0.48], yaw: 0.0, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(6)", center: [0.300002, 1.50001], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(7)", center: [0.76, 0.46], yaw: 0.0, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(8)", center: [-0.91, 2.46], yaw: 0.0, length: 3.2, thickness: 0.08, height: 0.1}
  - {name: "wall(9)", center: [0.65999, 1.5], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
boxes:
  - {name: "BOX_0", center: [-0.632595, -1.325], yaw: 0.523599, size: 0.3, height: 0.3}
  - {name: "BOX_1", center: [1.38219, -0.0347126], yaw: 0.523599, size: 0.3, height: 0.3}
  - {name: "BOX_2", center: [1.76719, -1.75155], yaw: -4.69282e-06, size: 0.3, height: 0.3}
# The nine sections of map 1 (map1-sections.png); APPROXIMATE to a few centimetres.
sections:
  - {name: "1", rect: [-2.5, -2.5, -2.17, 1.5]}
  - {name: "2", rect: [-2.5, 1.5, 0.26, 2.42]}
  - {name: "3", rect: [-0.09, 0.42, 0.26, 1.5]}
  - {name: "4", rect: [-0.09, -0.44, 1.13, 0.42]}
  - {name: "5", rect: [0.26, -2.5, 2.5, -0.44]}
  - {name: "6", rect: [-2.09, -2.5, 0.26, -0.52]}
  - {name: "7", rect: [-2.09, -0.52, -0.17, 1.42]}
  - {name: "8", rect: [1.13, -0.44, 2.5, 0.42]}
  - {name: "9", rect: [0.7, 0.42, 2.5, 2.5]}
starts:
  section1: [-2.31867, -2.11749, 1.5708]
  section6: [-1.4, -1.9, 1.5708]
  team:
    - [-2.31867, -2.11749, 1.5708]
    - [-1.36439, 0.6108, 1.5708]
    - [1.25592, 0.737, 1.5708]
goals:
  checkpoint: {center: [-0.57, 1.14], radius: 0.6}
