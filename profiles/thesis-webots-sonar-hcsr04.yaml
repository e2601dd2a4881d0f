# The thesis Webots robot, prototype 2, with an HC-SR04 model instead of the thesis's sonar (a
# named alternative; the thesis's own is thesis-webots-sonar).
name: thesis-webots-sonar-hcsr04
control_step_s: 0.003           # the controllers' step(3), as if basicTimeStep were 3 ms; the .wbt's
                                # is Webots' default 32 ms (the -32ms profiles)
point_correction_m: 0.04        # the thesis point map subtracts 4 cm from each distance (FACTS.md 1.4)
body:
  radius_m: 0.078               # collision cylinder of the sensor base (the body itself is 0.075)
  mass_kg: 0.34                 # Webots default density 1000 kg/m3 over the body cylinder, plus wheels
wheels:
  radius_m: 0.035
  axle_m: 0.14                  # hinge anchors at x = +-0.07 in the .wbt
  odometry_axle_m: 0.1497       # what the thesis controllers use
  max_speed_rad_s: 10           # RotationalMotor maxVelocity: not set in the .wbt, Webots default 10
  max_accel_rad_s2: 1000        # Webots acceleration -1 (unlimited, torque-bound): 10 rad/s in 10 ms
encoders: {noise_rad: 0, resolution_rad: 0}   # Webots PositionSensor defaults: exact
compass: {present: true, noise: 0}
gps: {present: true, accuracy_m: 0}
bumper: {present: false}
# Sonar: the thesis gives no table, so the cone and the noise follow the HC-SR04 datasheet
# (2 cm - 4 m, 15 deg measuring angle, 3 mm resolution) while the range and the units stay the
# thesis's (cm, 2 m, "200 = nothing"), so the thesis controllers read it as they read the lasers.
distance_sensor_defaults:
  ring_radius_m: 0.08
  height_m: 0.085
  type: sonar
  lookup_table: [[0, 2, 0], [0.02, 2, 0.005], [2, 200, 0.005]]   # cm; 0.5 % relative sigma
  number_of_rays: 5
  aperture: 0.2618                         # 15 deg cone
  gaussian_width: 1
  resolution: 0.3                          # 3 mm, in cm
distance_sensors:                # prototype 2: five front sensors 45 deg apart, one at the back
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45}
  - {name: ds_2, angle_deg: -90}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 90}
  - {name: ds_5, angle_deg: 45}
