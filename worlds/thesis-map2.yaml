# Thesis map 2, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.
# Frame: x east, y north, metres, radians, origin at the arena centre.
name: thesis-map2
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "wall(0)", center: [0.57, 0.8], yaw: -3.14159, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(1)", center: [-1.16122, 1.144], yaw: 0.785405, length: 4.0, thickness: 0.08, height: 0.1}
  - {name: "wall(2)", center: [0.09, -0.82], yaw: -1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(3)", center: [-0.98, -1.04], yaw: -1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(4)", center: [2.42999, 1.43001], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(5)", center: [0.57, -1.14], yaw: 1.01503e-06, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(6)", center: [0.1, -0.16999], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(7)", center: [-1.42, -1.0], yaw: 1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(8)", center: [1.03001, -0.169991], yaw: 1.5708, length: 3.2, thickness: 0.08, height: 0.1}
  - {name: "wall(9)", center: [1.86764, -1.83187], yaw: 0.785405, length: 2.0, thickness: 0.08, height: 0.1}
boxes:
  - {name: "BOX_0", center: [-0.812602, -0.965], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_1", center: [-1.64782, -2.06471], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_2", center: [1.50719, -0.56155], yaw: -4.69282e-06, size: 0.3, height: 0.3}
starts:
  section1: [-2.31867, -2.11749, 1.5708]
  section6: [-1.4, -1.9, 1.5708]
  team:
    - [-2.31867, -2.11749, 1.5708]
    - [-1.36439, 0.6108, 1.5708]
    - [1.25592, 0.737, 1.5708]
