diagram: manipulator
description: "Two-link arm, Elman compensator (14)-(15) as printed (paper 002)"
base: manipulator-rbf-paper
config:
  controller: !Elman {}
  sliding: {lam: [2.0, 2.0]}       # the paper's alpha = 2 for the Elman compensator
  robust: {gain: [0.3, 0.3]}       # eps_N + b_d, chosen 0.3 (docs/manipulator.md)
