# Prototype 1 on the 45 deg ring of Figure 27 with the HC-SR04 model (a named alternative to the
# thesis's sonar, thesis-webots-p1-sonar); the ring is prototype 2's, so the sensors are too.
extends: thesis-webots-sonar-hcsr04
name: thesis-webots-p1-sonar-hcsr04
