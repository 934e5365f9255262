# Paper 003, Sec. 5: unmanned-helicopter attitude, prescribed-performance backstepping
# (64)/(68) with the RBF network (66) and the DOB (67), time-delay term h and
# disturbance d = 2 sin(2 t + 0.6). Printed inertia reading, 50 Hz. Every config value is
# the code default (the paper's Table 1 and Sec. 5 values, and the project's readings of
# its gaps: docs/helicopter.md, readings), so `config:` is empty here; the run is the
# default 10 s (the paper's shorter run).
diagram: helicopter
description: "Helicopter attitude, prescribed-performance backstepping + RBF + DOB, printed law, 50 Hz, 10 s (paper 003 Figs. 1-9)"
# RK2 with a fixed 5 ms step (the delay buffer and plant log run at 5 ms): metrics agree with RK3
# to 1e-5 rad and it is 25 % cheaper (benchmarks/bench_helicopter.py).
integrator: {integration_scheme: runge_kutta2, max_step_size: 0.005, use_error_control: false}
check_interval_s: 0.5
config: {}
