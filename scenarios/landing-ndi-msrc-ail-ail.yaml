# Baseline with the Fig. 8 failures (MSRC, minimum-norm K1 over five surfaces).
diagram: landing
base: landing-msrc-ail-ail
description: "NDI baseline landing, MSRC, left aileron +8 deg + right aileron -10 deg at 8 s"
config:
  controller: !Ndi {}
  trajectory: {flare: !TimeFlare {lead_s: 0.0}}   # no lead: the NDI calibrated the sink target
