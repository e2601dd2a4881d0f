# thesis-webots at the .wbt's real time step: step(3) on a 32 ms basicTimeStep (issue 15 s. 3).
extends: thesis-webots
name: thesis-webots-32ms
webots_step:                     # the .wbt: WorldInfo {} (basicTimeStep 32 ms), controllers step(3)
  basic_time_step_ms: 32
  controller_step_ms: 3          # -> one controller step per 32 ms (sim/webots_step.hpp)
