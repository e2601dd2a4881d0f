# The thesis Webots robot, prototype 2, with an HC-SR04 model instead of the thesis's sonar (a
# named alternative; the thesis's own is thesis-webots-sonar).
extends: thesis-webots-sonar
name: thesis-webots-sonar-hcsr04
# Sonar: the thesis gives no table, so the cone and the noise follow the HC-SR04 datasheet
# (2 cm - 4 m, 15 deg measuring angle, 3 mm resolution) while the range and the units stay the
# thesis's (cm, 2 m, "200 = nothing"), so the thesis controllers read it as they read the lasers.
distance_sensor_defaults:
  lookup_table: [[0, 2, 0], [0.02, 2, 0.005], [2, 200, 0.005]]   # cm; 0.5 % relative sigma
  number_of_rays: 5
  aperture: 0.2618                         # 15 deg cone
  gaussian_width: 1
  resolution: 0.3                          # 3 mm, in cm
distance_sensors:                # prototype 2's ring; ds_4 without the .wbt's resolution 1
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45}
  - {name: ds_2, angle_deg: -90}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 90}
  - {name: ds_5, angle_deg: 45}
