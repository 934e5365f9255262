# Monte Carlo of paper 000's F-16 landing with the Fig. 6 failure pair (left
# elevator and left aileron hardovers): turbulence seed (each draw's scenario seed),
# turbulence intensity W20, both failure times and both hardover positions, drawn
# at random; ABNC with single-surface reconfiguration (SSRC), ABNC with
# multi-surface reconfiguration (MSRC) and the NDI baseline (SSRC) over the same
# draws.  Success: touchdown inside the pill box (paper Table 1: x, y, V_T, sink
# rate, bank); pill_box.worst is the variable with the smallest margin.
description: "F-16 landing, SSRC vs MSRC vs NDI: turbulence seed, W20, elevator + aileron failure times and positions (Monte Carlo)"
base: landing-ssrc-el-ail
controllers:
  - {name: ssrc}
  - {name: msrc, scenario: landing-msrc-el-ail}
  - {name: ndi, scenario: landing-ndi-el-ail}
vary:
  - {name: w20_kt, keys: [config.wind.turbulence.w20_kt], distribution: !Uniform {min: 15.0, max: 45.0}}
  - {name: elevator_time_s, keys: ["config.failures[0].time_s"], distribution: !Uniform {min: 5.0, max: 40.0}}
  - {name: elevator_deg, keys: ["config.failures[0].position_deg"], distribution: !Uniform {min: -10.0, max: 10.0}}
  - {name: aileron_time_s, keys: ["config.failures[1].time_s"], distribution: !Uniform {min: 5.0, max: 40.0}}
  - {name: aileron_deg, keys: ["config.failures[1].position_deg"], distribution: !Uniform {min: -10.0, max: 10.0}}
num_samples: 12
random_seed: 8
seed_samples: true
metrics: [pill_box.worst, pill_box.sink_rate.margin, pill_box.x.margin, pill_box.y.margin, pill_box.bank.margin, pill_box.V_T.margin]
success: {metric: pill_box.pass}
envelope:
  - {x: elevator_deg, y: aileron_deg, metric: success}
  - {x: w20_kt, y: elevator_deg, metric: success}
