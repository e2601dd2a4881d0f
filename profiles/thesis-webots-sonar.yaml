# The thesis Webots robot, prototype 2, with the thesis's sonar: the .wbt's DistanceSensor with
# type "sonar" (l.735): one ray, table [0 0 0; 2 200 0], no noise, echo lost beyond 22.5 deg.
# The HC-SR04 model that stood here is thesis-webots-sonar-hcsr04.
extends: thesis-webots
name: thesis-webots-sonar
distance_sensor_defaults:       # the .wbt's DistanceSensor with type "sonar" (l.735): one ray
  type: sonar                   # (numberOfRays 1), the lasers' table, echo lost beyond 22.5 deg
