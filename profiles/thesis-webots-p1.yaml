# The thesis Webots robot, prototype 1 as chapter 9.1 reads its sensors ("como se ilustra en la
# Figura 27", l.882): six lasers on the 45 deg ring of Figure 27 (s. 7.2, l.682), which is the ring
# of prototype 2, so only the explorer differs. The 60 deg base of s. 7.1 is thesis-webots-p1-60.
extends: thesis-webots
name: thesis-webots-p1
