# Paper 001 (RBV attitude, Fig. 8), spec rbv.md Section 6, S1: nominal aerodynamics (P0).
# M 6 coast at 35 km, alpha steps 2 -> 10 -> 4 -> 8 deg, bank 0 -> 60 -> -60 -> 0 deg.
# The code defaults are the spec's values: vehicle, initial state, command schedule and
# every gain (Section 4.6 [C] choices); only the run and the robust term are set here.
diagram: rbv
description: "RBV S1 nominal: NDI + SHL network + robust term, alpha/bank manoeuvre at M 6, 35 km (paper 001 Fig. 8)"
duration_s: 60.0                  # the command schedule ends at 50 s; 10 s to settle
# fixed 10 ms RK3 steps, one per controller sample
integrator: {max_step_size: 0.01, use_error_control: false}
config:
  controller: !Nn
    # the paper's design has the robust term; Upsilon = 0.05 rad/s (docs/rbv.md, R2)
    robust_term: {upsilon: 0.05}
