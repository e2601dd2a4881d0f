# The prototype 1 60 deg base of s. 7.1 (thesis-webots-p1-60) with the thesis's sonar (l.735).
extends: thesis-webots-p1-60
name: thesis-webots-p1-60-sonar
distance_sensor_defaults:       # the .wbt's DistanceSensor with type "sonar" (l.735): one ray
  type: sonar                   # (numberOfRays 1), the lasers' table, echo lost beyond 22.5 deg
