# Thesis map 5, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.
# Frame: x east, y north, metres, radians, origin at the arena centre.
# the team starts are not all free in this map and are left out
name: thesis-map5
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "wall(0)", center: [-0.39377, -0.330622], yaw: -2.3562, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(1)", center: [2.45, 0.440027], yaw: 1.5708, length: 4.0, thickness: 0.08, height: 0.1}
  - {name: "wall(2)", center: [-0.308399, -0.698404], yaw: -0.785397, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(3)", center: [0.182071, -0.896094], yaw: -2.3562, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(4)", center: [1.93999, -0.10999], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(5)", center: [1.59, 1.93], yaw: -1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(6)", center: [1.72351, 1.08352], yaw: -2.3562, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(7)", center: [-1.17785, -1.18105], yaw: 2.3562, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(8)", center: [-0.618382, -0.842897], yaw: 2.3562, length: 3.2, thickness: 0.08, height: 0.1}
  - {name: "wall(9)", center: [1.03999, 1.43], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
boxes:
  - {name: "BOX_0", center: [1.2774, -2.165], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_1", center: [0.21218, 1.42529], yaw: 1.8326, size: 0.3, height: 0.3}
  - {name: "BOX_2", center: [-1.28281, 1.16845], yaw: -4.69282e-06, size: 0.3, height: 0.3}
starts:
  section1: [-2.31867, -2.11749, 1.5708]
  section6: [-1.4, -1.9, 1.5708]
