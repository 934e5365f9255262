# Baseline with the Fig. 6 failures (SSRC).
diagram: landing
base: landing-ssrc-el-ail
description: "NDI baseline landing, SSRC, left elevator -8 deg at 10 s + left aileron +8 deg at 8 s"
config:
  controller: !Ndi {}
  trajectory: {flare: !TimeFlare {lead_s: 0.0}}   # no lead: the NDI calibrated the sink target
