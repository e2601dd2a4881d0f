# GCtronic e-puck (version 1), as the Webots E-puck PROTO models it (docs/robot-profiles.md):
# Webots User Guide "GCtronic's e-puck" and projects/robots/gctronic/e-puck/protos/E-puck.proto,
# E-puckDistanceSensor.proto (R2022b); GCtronic's e-puck pages for the wheel and axle figures.
name: e-puck
control_step_s: 0.032           # basicTimeStep 32 ms, the TIME_STEP of the Webots e-puck examples
body:
  radius_m: 0.037               # the PROTO's collision cylinder (r 0.037 m, 45 mm high); ~70 mm body
  mass_kg: 0.15                 # the PROTO's Physics mass (version 1; version 2: 0.13 kg)
wheels:
  radius_m: 0.0205              # 41 mm wheel diameter (GCtronic; the PROTO's bounding cylinder: 0.02)
  axle_m: 0.052                 # hinge anchors at y = +-0.026 m
  odometry_axle_m: 0.052
  max_speed_rad_s: 6.28         # RotationalMotor maxVelocity: 1000 motor steps/s (version 2: 7.536)
  max_accel_rad_s2: 1000        # Webots acceleration -1 (unlimited): an estimate, not a datasheet value
encoders: {noise_rad: 0, resolution_rad: 0.00628}   # PositionSensor resolution 2 pi / 1000 steps
compass: {present: false}       # the e-puck has none (its accelerometer and gyro are not modelled)
gps: {present: false}
bumper: {present: false}
# Eight infra-red proximity sensors ps0..ps7 (E-puckDistanceSensor): lookupTable in the sensor's
# raw units (4095 touching, 67.19 at 7 cm; relative noise in the third column), type infra-red,
# one ray, aperture 0.1 rad. Mount: the PROTO's translations; angle: the direction of each
# sensor's ray after the PROTO's two rotations (it also tilts 9 deg up, which is dropped);
# height 0.038 m (0.033 + the sensor solid's 0.005).
distance_sensor_defaults:
  height_m: 0.038
  type: infra-red
  lookup_table: [[0, 4095, 0.002], [0.005, 2133.33, 0.003], [0.01, 1465.73, 0.007],
                 [0.015, 601.46, 0.0406], [0.02, 383.84, 0.01472], [0.03, 234.93, 0.0241],
                 [0.04, 158.03, 0.0287], [0.05, 120, 0.04225], [0.06, 104.09, 0.03065],
                 [0.07, 67.19, 0.04897]]
  number_of_rays: 1
  aperture: 0.1
distance_sensors:
  - {name: ps0, pose: [0.030, -0.010, -17.23]}
  - {name: ps1, pose: [0.022, -0.025, -45.88]}
  - {name: ps2, pose: [0.000, -0.031, -90.00]}
  - {name: ps3, pose: [-0.030, -0.015, -151.49]}
  - {name: ps4, pose: [-0.030, 0.015, 151.22]}
  - {name: ps5, pose: [0.000, 0.031, 90.00]}
  - {name: ps6, pose: [0.022, 0.025, 45.79]}
  - {name: ps7, pose: [0.030, 0.010, 17.14]}
