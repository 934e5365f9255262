# Flare calibration case (spec section 10 item 3): the non-learning NDI baseline in calm air.
diagram: landing
base: landing-calm
description: "NDI baseline landing in calm air (flare calibration case)"
config:
  controller: !Ndi {}
  trajectory: {flare: !TimeFlare {lead_s: 0.0}}   # no lead: the NDI calibrated the sink target
