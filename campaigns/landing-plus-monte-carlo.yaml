# Monte Carlo of the F-16 landing with the Fig. 6 failure pair (left elevator and left
# aileron hardovers, SSRC) for ABNC+ v3, NDI+ v3 (issue 21: landing-v3-*) and the ABNC as
# published (issue 16 shipped this file with the issue-16 ABNC+ and NDI+): each draw
# has its own turbulence seed, W20 in [15, 45] kt (the POE row follows W20), both failure
# times in [5, 60] s and both hardover positions in [-10, 10] deg; the spec's shear steps.
# Success: touchdown inside the pill box (paper Table 1); pill_box.worst names the variable
# with the smallest margin.  Draws whose hardovers have no static trim (the analysis's
# trim_fixed_surfaces) are counted apart (benchmarks/landing_plus_v3_mc.py).
description: "F-16 landing Monte Carlo, Fig. 6 failure pair: ABNC+ v3 vs NDI+ v3 vs ABNC as published (W20 15-45 kt, t_f 5-60 s, +-10 deg, random seeds)"
base: landing-v3-ssrc-el-ail
set: [config.wind.turbulence.poe=0]
controllers:
  - {name: abnc_plus}
  - {name: ndi_plus, scenario: landing-v3-ndi-el-ail}
  - {name: abnc, scenario: landing-ssrc-el-ail}
vary:
  - {name: w20_kt, keys: [config.wind.turbulence.w20_kt], distribution: !Uniform {min: 15.0, max: 45.0}}
  - {name: elevator_time_s, keys: ["config.failures[0].time_s"], distribution: !Uniform {min: 5.0, max: 60.0}}
  - {name: elevator_deg, keys: ["config.failures[0].position_deg"], distribution: !Uniform {min: -10.0, max: 10.0}}
  - {name: aileron_time_s, keys: ["config.failures[1].time_s"], distribution: !Uniform {min: 5.0, max: 60.0}}
  - {name: aileron_deg, keys: ["config.failures[1].position_deg"], distribution: !Uniform {min: -10.0, max: 10.0}}
num_samples: 40
random_seed: 1616
seed_samples: true
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.y.value, pill_box.V_T.value]
success: {metric: pill_box.pass}
envelope:
  - {x: elevator_deg, y: aileron_deg, metric: success}
  - {x: w20_kt, y: elevator_deg, metric: success}
