# Thesis map 3, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.
# Frame: x east, y north, metres, radians, origin at the arena centre.
# the team starts are not all free in this map and are left out
# start section6 is not free in this map and is left out
name: thesis-map3
arena: {center: [0, 0], size: [5.0, 5.0], wall_thickness: 0.1, wall_height: 0.1}
walls:
  - {name: "wall(0)", center: [-1.64271, -2.10786], yaw: 0.785405, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(1)", center: [-2.03654, 0.618589], yaw: 1.30901, length: 4.0, thickness: 0.08, height: 0.1}
  - {name: "wall(2)", center: [1.26, -0.72], yaw: -1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(3)", center: [-1.18, 0.46], yaw: -1.0472, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(4)", center: [2.40999, -1.51999], yaw: 1.5708, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(5)", center: [-0.4, -1.75], yaw: -1.5708, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(6)", center: [0.630468, 0.500919], yaw: 2.8798, length: 2.0, thickness: 0.08, height: 0.1}
  - {name: "wall(7)", center: [1.01958, 1.49148], yaw: 2.618, length: 1.0, thickness: 0.08, height: 0.1}
  - {name: "wall(8)", center: [0.433445, -0.524993], yaw: 2.0944, length: 3.2, thickness: 0.08, height: 0.1}
  - {name: "wall(9)", center: [2.04999, 1.6898], yaw: 2.0944, length: 2.0, thickness: 0.08, height: 0.1}
boxes:
  - {name: "BOX_0", center: [0.7374, -1.945], yaw: 1.5708, size: 0.3, height: 0.3}
  - {name: "BOX_1", center: [-0.227261, 1.6526], yaw: 1.04721, size: 0.3, height: 0.3}
  - {name: "BOX_2", center: [-1.24281, -0.731549], yaw: 1.30899, size: 0.3, height: 0.3}
starts:
  section1: [-2.31867, -2.11749, 1.5708]
