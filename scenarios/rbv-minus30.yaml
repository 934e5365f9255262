# S1 with the paper's 30 % aerodynamic moment perturbation (spec 3.6, reading A9):
# the plant's Cl, Cm, Cn are multiplied by 0.7 from t = 0; the controller's model is nominal.
diagram: rbv
description: "RBV S1, moment coefficients x 0.7 (-30 %) from t = 0: NDI + SHL network + robust term"
base: rbv
config:
  plant: {perturbation: {scale: [0.7, 0.7, 0.7]}}
