# A small world where the thesis explorer dithers (issue 14 item 14): a 1.01 m arena with one
# 0.23 m box near a corner start. Found among random small worlds (1-2 m arenas, 1-3 boxes,
# corner starts); with the thesis's rules the robot alternates -45 and +45 deg at one node from
# its first node on, with thesis-webots, thesis-webots-p1 and pololu-3pi-plus alike.
name: dithering-box-1m
arena: {center: [0, 0], size: [1.01, 1.01], wall_thickness: 0.05, wall_height: 0.1}
boxes:
  - {name: b0, center: [-0.17, -0.13], yaw: 1.11, size: 0.23, height: 0.2}
starts:
  corner: [-0.35, -0.35, 2.5]
