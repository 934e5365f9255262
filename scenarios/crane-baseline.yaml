# The same sliding-mode law (12) without the two networks and without saturation
# compensation (the actuators still limit the force to 15 N).
diagram: crane
base: crane
description: "3-D crane, HJI sliding mode (12) without networks, step targets (1, 0.5, 1.5) m, 15 N"
config:
  use_saturation_network: false
  use_disturbance_network: false
