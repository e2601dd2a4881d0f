# Thesis map 4, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.
# Frame: x east, y north, metres, radians, origin at the arena centre.
name: thesis-map4
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "wall(0)", center: [0.204959, -1.9413], yaw: 2.618, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(1)", center: [1.13482, -1.11559], yaw: 2.3562, length: 4.0, thickness: 0.08, height: 0.1}
  - {name: "wall(2)", center: [1.1902, 0.082823], yaw: -2.0944, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(3)", center: [1.08, -0.59], yaw: -1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(4)", center: [-0.22342, -0.96411], yaw: -2.87979, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(5)", center: [2.09, -1.64], yaw: 1.01503e-06, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(6)", center: [-0.3, -0.02999], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(7)", center: [1.6, -2.08], yaw: 1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(8)", center: [2.42001, 0.840009], yaw: 1.5708, length: 3.2, thickness: 0.08, height: 0.1}
  - {name: "wall(9)", center: [-2.44001, 1.43], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
boxes:
  - {name: "BOX_0", center: [-1.72259, -0.395], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_1", center: [-1.50782, 1.60529], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_2", center: [0.822977, 0.99345], yaw: -1.04721, size: 0.3, height: 0.3}
starts:
  section1: [-2.31867, -2.11749, 1.5708]
  section6: [-1.4, -1.9, 1.5708]
  team:
    - [-2.31867, -2.11749, 1.5708]
    - [-1.36439, 0.6108, 1.5708]
    - [1.25592, 0.737, 1.5708]
