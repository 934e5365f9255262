diagram: rbv
description: "RBV S2: +30 % moment perturbation step at 20 s, NDI baseline"
base: rbv-onset
config:
  controller: !Ndi {}
