# The thesis Webots robot with the prototype 1 sensor base of s. 7.1 (six lasers 60 deg apart):
# the named alternative to Figure 27's 45 deg ring (thesis-webots-p1).
name: thesis-webots-p1-60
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
distance_sensor_defaults:
  ring_radius_m: 0.08
  height_m: 0.085
  type: laser
  lookup_table: [[0, 0, 0], [2, 200, 0]]   # value in cm, up to 2 m, no noise
  aperture: 0.01                           # for a laser: the spot radius (m), no effect on rays
distance_sensors:                # prototype 1: six sensors 60 deg apart (thesis s. 7.1)
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -60}
  - {name: ds_2, angle_deg: -120}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 120}
  - {name: ds_5, angle_deg: 60}
