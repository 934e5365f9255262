# Issue 21 target "calm air: every case is still in the box": ABNC+ v3 in the five paper cases
# and NDI+ v3 in its two, with no turbulence and no shear steps (one run each: in calm air the
# seed draws nothing).  docs/landing.md, "Landing v3".
description: "Landing v3 in calm air: ABNC+ v3 (5 paper cases), NDI+ v3 (2)"
base: landing-v3-ssrc-nominal
set: [config.wind.turbulence.enabled=false, "config.wind.east_steps_mps=[]", "config.wind.down_steps_mps=[]"]
controllers:
  - {name: abnc_plus_ssrc_nominal}
  - {name: abnc_plus_ssrc_el_ail, scenario: landing-v3-ssrc-el-ail}
  - {name: abnc_plus_msrc_nominal, scenario: landing-v3-msrc-nominal}
  - {name: abnc_plus_msrc_el_ail, scenario: landing-v3-msrc-el-ail}
  - {name: abnc_plus_msrc_ail_ail, scenario: landing-v3-msrc-ail-ail}
  - {name: ndi_plus_ssrc_nominal, scenario: landing-v3-ndi-nominal}
  - {name: ndi_plus_ssrc_el_ail, scenario: landing-v3-ndi-el-ail}
vary:
  - {name: turbulence_seed, keys: [seed], values: [0]}
num_samples: 1
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.V_T.value, pill_box.y.value, pill_box.bank.value, envelope.phi_max_abs_deg, throttle.saturated_s]
success: {metric: pill_box.pass}
