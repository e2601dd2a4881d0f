# The thesis Webots robot with the prototype 1 sensor base of s. 7.1 (six lasers 60 deg apart):
# the named alternative to Figure 27's 45 deg ring (thesis-webots-p1).
extends: thesis-webots-p1
name: thesis-webots-p1-60
distance_sensors:                # prototype 1: six sensors 60 deg apart (thesis s. 7.1)
  - {name: ds_0, angle_deg: 0}
  - {name: ds_1, angle_deg: -60}
  - {name: ds_2, angle_deg: -120}
  - {name: ds_3, angle_deg: 180}
  - {name: ds_4, angle_deg: 120}
  - {name: ds_5, angle_deg: 60}
