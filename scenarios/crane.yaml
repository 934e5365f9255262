# Paper 004, Sec. 4, Figs. 3-6: 3-D overhead crane, adaptive HJI sliding mode (13) with the
# saturation-error and disturbance RBF networks, |u| <= 15 N, step targets as printed
# (results' targets x 1.0 m, y 0.5 m, l 1.5 m), Coulomb friction 3 sgn(velocity).
# Readings and choices (gamma, networks): docs/crane.md. Every config value is the code
# default (Table values of the paper, and gamma = 0.2, 500 Hz and the two networks of
# docs/crane.md), so `config:` is empty here.
diagram: crane
description: "3-D crane, adaptive HJI sliding mode + 2 RBF nets, step targets (1, 0.5, 1.5) m, 15 N (paper 004 Figs. 3-6)"
duration_s: 20.0
# Fixed 2 ms step (Drake's default RK3) aligned with the 500 Hz controller holds; 1 kHz gives
# the same metrics to 1 mm and 0.1 deg (benchmarks/bench_crane.py --rates).
integrator: {max_step_size: 0.002, use_error_control: false}
check_interval_s: 0.5
config: {}
