# Paper 002, Elman compensator (14)-(15) with the remedy it needs: the adaptation
# gain Gamma raised from 20 to 1000.  None of the three listed remedies helps here
# (prefilter, k = 0.001 e-modification: rms error unchanged at ~0.15 rad; the
# torques stay below 45 N m so a limit never acts): the 5 wide Gaussians are
# almost constant along the trajectory, so with Gamma = 20 the law learns only the
# mean of f.  Gamma = 1000 is the smallest of {20, 200, 500, 1000, 2000} that
# settles and beats the baseline on both joints by 2x (docs/manipulator.md).
diagram: manipulator
description: "Two-link arm, Elman compensator (14)-(15) with adaptation gain 1000 (paper 002)"
duration_s: 20.0
seed: 0
# RK3 with a fixed 2 ms step = the controller period: the torque is constant on each
# step (zero-order hold), so error control would only add work.
integrator: {scheme: runge_kutta3, max_step_s: 0.002, accuracy: 1.0e-6, fixed_step: true}
check_interval_s: 1.0
config:
  controller: elman
  controller_period_s: 0.002
  log_period_s: 0.01
  elman_gamma: 1000.0
