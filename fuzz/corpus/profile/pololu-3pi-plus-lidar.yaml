# Pololu 3pi+ 32U4 Standard edition with the VL53L0X ring and an RPLidar A1 on top.
name: pololu-3pi-plus-lidar
control_step_s: 0.01
body:
  radius_m: 0.0485              # 9.7 cm diameter
  mass_kg: 0.145                # about 97 g without batteries, plus four AAA cells
wheels:
  radius_m: 0.016               # 32 mm wheels
  axle_m: 0.096                 # wheel spacing, about 9.6 cm (not an official figure)
  odometry_axle_m: 0.096
  max_speed_rad_s: 93.75        # Standard edition 30:1, 1.5 m/s / 0.016 m
  max_accel_rad_s2: 250         # about 4 m/s2: an estimate for the 30:1 gearmotors, not a datasheet value
encoders:
  counts_per_wheel_turn: 358.3  # 12 counts per motor turn x 29.86:1
compass: {present: true, noise: 0.02}   # LIS3MDL after calibration: about 1 deg of heading
gps: {present: true, accuracy_m: 0}     # ground truth for evaluation only
bumper: {present: true, arc_deg: 100}   # two bump sensors across the front
# LSM6DS33 z gyro (docs/robot-profiles.md): noise density 7 mdps/sqrt(Hz) (datasheet, typical);
# range 1000 dps with 35 mdps/LSB (datasheet sensitivity at the Pololu library's full scale);
# bias after the usual start-up calibration 0.1 dps and its drift: estimates.
gyro:
  noise_density_rad_s_sqrt_hz: 1.2217e-4   # 7 mdps/sqrt(Hz)
  bias_sigma_rad_s: 1.745e-3               # 0.1 dps: estimate (0.05 dps/degC x 2 degC)
  bias_drift_rad_s_sqrt_s: 7.1e-5          # estimate: 0.1 dps of walk over 10 minutes
  resolution_rad_s: 6.109e-4               # 35 mdps/LSB
  range_rad_s: 17.453                      # +-1000 dps
# Real wheels (docs/robot-profiles.md): Borenstein's Ed and Eb and a random slip; estimates.
motion_model:
  enabled: true
  wheel_diameter_ratio: 1.002   # the two 32 mm tyres differ by 0.064 mm
  axle_scale: 1.02              # effective contact 1 mm outside each 7 mm tyre's centre line
  slip_variance_m2_per_m: 1.0e-6  # sigma 1 mm per metre rolled, per wheel, slow and steady
  slip_speed_scale_m_s: 1.0     # slip variance doubles at 1 m/s
  slip_accel_scale_m_s2: 2.0    # and at 2 m/s^2 (a fifth of the traction limit mu g, mu ~ 1)
# A ring of six VL53L0X time-of-flight sensors at the thesis's prototype-2 angles.
# Datasheet: up to 2 m (long-range mode), 25 deg field of view, ranging error about 3 % up to
# 1.2 m and 5 % beyond, 33 ms default timing budget. Value in mm.
distance_sensor_defaults:
  ring_radius_m: 0.045
  height_m: 0.05
  type: generic
  lookup_table: [[0, 0, 0], [0.03, 30, 0.03], [1.2, 1200, 0.03], [2, 2000, 0.05]]
  number_of_rays: 5
  aperture: 0.4363              # 25 deg
  gaussian_width: 1
  resolution: 1                 # 1 mm
  sampling_period_s: 0.033
distance_sensors:
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -45}
  - {name: ds_2, angle_deg: -90}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 90}
  - {name: ds_5, angle_deg: 45}
lidars:
  - name: lidar                 # RPLidar A1: 0.15-12 m, 5.5 Hz, about 1450 points per turn
    pose: [0, 0, 0]
    height_m: 0.1
    min_range_m: 0.15
    max_range_m: 12
    rate_hz: 5.5
    points_per_scan: 1450
    range_noise_m: 0.005        # datasheet: resolution < 1 % of range, about 0.5 cm near
    range_noise_rel: 0.01
