# Paper 000 (ABNC), Sec. III-IV, Fig. 6 normal case: F-16 landing with the full
# ABNC cascade, SSRC, moderate Dryden turbulence along body x and the shear steps.
# The code defaults are the paper's values (Table 2 gains, Sec. III path and winds,
# spec section 8); this file states only what differs.  Readings: docs/landing.md and
# docs/landing-spec.md.
diagram: landing
description: "ABNC SSRC landing, winds, no failure (paper 000 Fig. 6, normal case)"
duration_s: 215.0           # the path takes ~185-200 s; touchdown ends the run (status ok)
# fixed-step RK3 at the 20 ms controller period (docs/landing.md, "Real-time factor")
integrator: {max_step_size: 0.02, use_error_control: false}
check_interval_s: 0.5       # divergence checks twice a second
config:
  # differential-tail roll fraction k = 0.36, reading R15: reproduces the healthy
  # deflections of Fig. 6b (the plant's default 0.17 is the panel-geometry estimate)
  plant: {diff_elevator_roll_fraction: 0.36}
  # flare (docs/landing.md, reading A): sink target calibrated on the NDI in calm air
  # (x = 200 m); the ABNC's feed-forward lead = 1/Gamma_gamma = 1/0.5 s, the time
  # constant of Table 2's flight-path loop (not calibrated)
  trajectory: {touchdown_sink_mps: 0.65, flare: !TimeFlare {lead_s: 2.0}}
