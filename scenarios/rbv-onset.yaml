# S2 (spec Section 6): nominal until 20 s, then the moment coefficients x 1.3 (step).
diagram: rbv
description: "RBV S2: +30 % moment perturbation as a step at t = 20 s (adaptation transient)"
base: rbv
config:
  plant: {perturbation: {scale: [1.3, 1.3, 1.3], onset_s: 20.0}}
