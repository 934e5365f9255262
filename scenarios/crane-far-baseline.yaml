# crane-far without the networks (the networks' effect on the second target set).
diagram: crane
base: crane-far
description: "3-D crane, HJI sliding mode (12) without networks, step targets (1, 1, 3) m, 15 N"
config:
  use_saturation_network: false
  use_disturbance_network: false
