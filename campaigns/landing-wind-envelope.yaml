# Where the published landing design holds (issue 16, section 1): pill-box success over
# the turbulence intensity W20 (the POE row follows W20, and W20 = 0 is calm) and a
# factor on the spec's side (+-5 m/s) and vertical (-3/+3 m/s) shear steps, for the
# paper's nominal case and its Fig. 6 failure pair (SSRC, left elevator -8 deg at
# 10 s, left aileron +8 deg at 8 s), turbulence seeds 0-7 in every cell.
# Controllers: the ABNC as published (Table 2/3 gains, SSRC), the NDI baseline, ABNC+ v3 and
# NDI+ v3 (issue 21, docs/landing.md "Landing v3"; SSRC), all over the same draws.
# The turbulence seed is the outermost grid entry, so that a campaign stopped early
# has every cell at the same number of seeds.
description: "F-16 landing wind envelope: W20 x shear scale x {nominal, Fig. 6}, 8 seeds; ABNC published, NDI, ABNC+ v3, NDI+ v3"
base: landing-ssrc-nominal
set: [config.wind.turbulence.poe=0]
controllers:
  - {name: abnc}
  - {name: ndi, scenario: landing-ndi-nominal}
  - {name: abnc_plus, scenario: landing-v3-ssrc-nominal}
  - {name: ndi_plus, scenario: landing-v3-ndi-nominal}
vary:
  - {name: turbulence_seed, keys: [seed], values: [0, 1, 2, 3, 4, 5, 6, 7]}
  - {name: shear_scale, keys: [config.wind.shear_scale], values: [0.0, 0.5, 1.0]}
  - {name: w20_kt, keys: [config.wind.turbulence.w20_kt], values: [0, 5, 10, 15, 20, 30, 45]}
  - name: case
    keys: [config.failures]
    choices:
      - "[]"
      - "[{surface: 0, time_s: 10.0, mode: hardover, position_deg: -8.0}, {surface: 2, time_s: 8.0, mode: hardover, position_deg: 8.0}]"
num_samples: 1
random_seed: 16
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.y.value, pill_box.V_T.value, pill_box.bank.value]
success: {metric: pill_box.pass}
envelope:
  - {x: w20_kt, y: shear_scale, metric: success, by: case}
