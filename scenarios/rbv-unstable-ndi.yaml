diagram: rbv
description: "RBV S3: statically unstable vehicle (x_cg 4.467 m), +30 % moment perturbation, NDI baseline"
base: rbv-unstable
config:
  controller: !Ndi {}
