# Baseline (spec section 7): exact NDI inverses of the healthy model in place of NN3-NN1.
diagram: landing
base: landing-ssrc-nominal
description: "NDI baseline landing, SSRC, winds, no failure (no paper value)"
config:
  controller: !Ndi {}
  trajectory: {flare: !TimeFlare {lead_s: 0.0}}   # no lead: the NDI calibrated the sink target
