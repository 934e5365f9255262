diagram: rbv
description: "RBV S1, moment coefficients x 0.7 (-30 %) from t = 0: NDI baseline"
base: rbv-minus30
config:
  controller: !Ndi {}
