diagram: rbv
description: "RBV S1, moment coefficients x 1.3 (+30 %) from t = 0: NDI baseline"
base: rbv-plus30
config:
  controller: !Ndi {}
