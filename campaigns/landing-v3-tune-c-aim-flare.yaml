# Issue 21, tuning step (c) touchdown point: step b plus the aim-point flare (!AimPointFlare: the sink-rate flare's exponential laid over the runway x, ending at x = 200 m, the pill box's centre; sink 0.7 m/s, trigger 9 m, lead 0.7 s for ABNC+ and 0 for NDI+ as before; height-error stiffness k = the flight-path loop's bandwidth, 1.0 1/s for ABNC+ (design aid) and 0.8 1/s for NDI+ (its K3 Gamma_gamma)).
# Tuning seeds 100-119 only (the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step c-aim-flare: tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}"]}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}"]}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}"]}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}"]}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail, set: [config.feedforward.thrust=true, config.controller.speed_signal=inertial, "config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 1.0}"]}
  - {name: ndi_plus_ssrc_nominal, scenario: landing-plus-ndi-nominal, set: ["config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.0, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 0.8}"]}
  - {name: ndi_plus_ssrc_el_ail, scenario: landing-plus-ndi-el-ail, set: ["config.trajectory.flare=!AimPointFlare {sink_mps: 0.7, lead_s: 0.0, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 0.8}"]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
