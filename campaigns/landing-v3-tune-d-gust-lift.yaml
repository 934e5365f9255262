# Issue 21, tuning step (d) gust lift: step b plus the constant-lift alpha feed-forward (E3) from the
# measured airspeed on NN3's alpha_d.  Step c (the aim-point flare) is not in it: on the tuning seeds
# it put x within 7-40 m (std) of the aim but landed hard (sink 1.1-3.0 m/s), so it was dropped
# (docs/landing.md, "Landing v3").  NDI+ unchanged from step 0: its K3 inverts the lift at the
# measured airspeed itself (the step-0 runs are its row).
# Tuning seeds 100-119 only (the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step d-gust-lift: tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true]}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true]}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true]}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true]}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, config.feedforward.gust_lift=true]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
