# Paper 002: two-link arm, adaptive RBF law (28)/(33) as printed (no remedies).
# The code defaults are the paper's values (controller, sliding gain 15, sign term
# 0.5, q_d, disturbance, arm, 60 % model error) and the 2 ms controller period
# (docs/manipulator.md, readings); only the run itself is set here.
diagram: manipulator
description: "Two-link arm, adaptive RBF law (28)/(33) as printed, no remedies (paper 002)"
duration_s: 20.0                  # the paper's 20 s figures
# fixed 2 ms RK3 steps, aligned to the controller and disturbance holds
integrator: {max_step_size: 0.002, use_error_control: false}
config:
  # a Meshcat replay at 25 frames/s: every frame falls on a 2 ms step, so recording
  # does not change the steps (and the numbers) of the run
  replay: {fps: 25.0}
