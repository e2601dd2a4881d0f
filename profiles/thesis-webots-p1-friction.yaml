# thesis-webots-p1 with the wheel-floor friction model (sim/friction_contact.hpp, issue 15 s. 4), at the
# .wbt's real step (thesis-webots-p1-32ms): ODE resolves the contact once per 32 ms basicTimeStep.
extends: thesis-webots-p1-32ms
name: thesis-webots-p1-friction
wheels:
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
  wheel_contact_points: 2        # Webots' cylinder-plane collider: one point per cap rim
