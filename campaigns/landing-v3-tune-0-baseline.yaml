# Issue 21, tuning step 0: ABNC+ and NDI+ as shipped (issue 16), the baseline of every
# later tuning step.  The five ABNC+ paper cases and the two NDI+ cases, turbulence seeds
# 100-119 (tuning seeds only; the report seeds 0-19 are never used to tune), the spec's
# winds (W20 = 30 kt, POE 1e-3, shear scale 1).  docs/landing.md, "Landing v3".
description: "Landing v3 tuning step 0: ABNC+ / NDI+ as shipped, 7 cases, tuning seeds 100-119"
base: landing-plus-ssrc-nominal
controllers:
  - {name: abnc_plus_ssrc_nominal}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-plus-ssrc-el-ail}
  - {name: abnc_plus_msrc_nominal, scenario: landing-plus-msrc-nominal}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-plus-msrc-el-ail}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-plus-msrc-ail-ail}
  - {name: ndi_plus_ssrc_nominal, scenario: landing-plus-ndi-nominal}
  - {name: ndi_plus_ssrc_el_ail, scenario: landing-plus-ndi-el-ail}
vary:
  - {name: turbulence_seed, keys: [seed], values: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, flare.trigger_x_m, flare.trigger_V_error_mps, flare.trigger_dh_m, throttle.saturated_s, envelope.phi_max_abs_deg]
success: {metric: pill_box.pass}
