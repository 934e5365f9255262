# crane-far without the networks (the networks' effect on the second target set).
diagram: crane
base: crane-far
description: "3-D crane, HJI sliding mode (12) without networks, step targets (1, 1, 3) m, 15 N"
config:
  saturation_network: null
  disturbance_network: null
  controller: {period_s: 0.001}
# At 1 kHz (the issue's rate): without the networks the axes stall where Coulomb friction
# holds them, and that point moves by ~5-7 mm between a 2 ms and a 1 ms controller
# (benchmarks/bench_crane.py --rates), so the baselines do not use the 2 ms of `crane`.
integrator: {integration_scheme: runge_kutta3, max_step_size: 0.001, use_error_control: false}
