# The report seeds of paper 000's F-16 landing (issue 21, issue 22): every paper case
# (SSRC and MSRC, normal and with the Fig. 6/7/8 failures) for the ABNC as published and
# the NDI baseline, each on turbulence seeds 0-19 at the spec's winds
# (W20 = 30 kt, POE 1e-3, shear scale 1: the scenarios' defaults).  A controller is a
# shipped scenario, named as it is, so that a gallery claim reads its k of n by name.
# ABNC+ and NDI+ on the same seeds: campaigns/landing-v3-report.yaml (issue 21).
# Success: touchdown inside the pill box (Table 1).  The gallery reads the committed
# results/campaigns/landing-report-seeds/ (neuroadapt campaign landing-report-seeds
# --workers 2 --out results/campaigns/landing-report-seeds).
description: "F-16 landing, report seeds 0-19: every paper case, ABNC as published and the NDI baseline"
base: landing-ssrc-nominal
controllers:
  - {name: landing-ssrc-nominal}
  - {name: landing-ssrc-el-ail, scenario: landing-ssrc-el-ail}
  - {name: landing-msrc-nominal, scenario: landing-msrc-nominal}
  - {name: landing-msrc-el-ail, scenario: landing-msrc-el-ail}
  - {name: landing-msrc-ail-ail, scenario: landing-msrc-ail-ail}
  - {name: landing-ndi-nominal, scenario: landing-ndi-nominal}
  - {name: landing-ndi-el-ail, scenario: landing-ndi-el-ail}
  - {name: landing-ndi-msrc-ail-ail, scenario: landing-ndi-msrc-ail-ail}
vary:
  - {name: turbulence_seed, keys: [seed], values: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
num_samples: 1
random_seed: 22
seed_samples: false
metrics: [pill_box.worst, pill_box.x.value, pill_box.sink_rate.value, pill_box.y.value, pill_box.V_T.value, pill_box.bank.value]
success: {metric: pill_box.pass}
