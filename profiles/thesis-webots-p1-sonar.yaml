# The thesis Webots robot, prototype 1 on the 45 deg ring of Figure 27 (l.928), with the thesis's
# sonar: the .wbt's DistanceSensor with type "sonar" (l.735).
extends: thesis-webots-p1
name: thesis-webots-p1-sonar
distance_sensor_defaults:       # the .wbt's DistanceSensor with type "sonar" (l.735): one ray
  type: sonar                   # (numberOfRays 1), the lasers' table, echo lost beyond 22.5 deg
