# Baseline of spec 4.7: the same two-time-scale NDI with v_ad = v_rb = 0.
diagram: rbv
description: "RBV S1 nominal, NDI baseline (no network, no robust term)"
base: rbv
config:
  controller: !Ndi {}
