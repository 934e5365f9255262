# Issue 21, tuning step (b) energy: the thrust feed-forward of systems/landing/energy.py (E2: the path's flight-path angle read 5 s ahead, the engine lag, and the speed schedule's rate) on NN3's throttle, and NN3's speed loop on the inertial speed (the kinetic energy; a body-x gust no longer drives the throttle). NDI+ unchanged: its K3 inverts the thrust for gamma_d itself (the step-0 runs are its row).
# Tuning seeds 100-119 only (the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step b-energy: tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial]}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial]}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial]}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial]}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
