# thesis-webots-p1 with the wheel-floor friction model (sim/friction_contact.hpp, issue 15 s. 4).
# As thesis-webots-p1: The thesis Webots robot, prototype 1 as chapter 9.1 reads its sensors ("como se ilustra en la
# Figura 27", l.882): six lasers on the 45 deg ring of Figure 27. The 60 deg base of s. 7.1 is
# thesis-webots-p1-60.
name: thesis-webots-p1-friction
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
  max_accel_rad_s2: 1e7         # Webots acceleration -1: the servo target jumps; the 10 N m torque
                                # limit and the floor (friction_contact) bound the wheels instead
friction_contact:                # every value from the .wbt or Webots' defaults (docs/robot-profiles.md)
  coulomb_friction: 1            # no ContactProperties in WorldInfo: the default coulombFriction 1
  max_torque_nm: 10              # RotationalMotor {} : maxTorque default 10 N m
  gravity_m_s2: 9.81             # WorldInfo {} : gravity default 9.81 m/s^2
  density_kg_m3: 1000            # Physics {} : density default 1000 kg/m^3, mass -1
  body_cylinder_radius_m: 0.075  # boundingObject USE Body: Cylinder radius 0.075 height 0.019
  body_cylinder_height_m: 0.019
  wheel_width_m: 0.01            # wheel_1/wheel_2: Cylinder radius 0.035 height 0.01
  caster_radius_m: 0.01          # CasterBall_1/2: Sphere radius 0.01
  caster_offset_m: 0.06          # BallJoint anchors at y = +-0.06 (the forward axis)
  casters: 2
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
distance_sensors:                # Figure 27 (s. 7.2, l.682): 45 deg apart, ds_3 at the back
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45}
  - {name: ds_2, angle_deg: -90}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 90, resolution: 1}   # the .wbt sets resolution 1 on ds_4 only
  - {name: ds_5, angle_deg: 45}
