diagram: manipulator
description: "Two-link arm, Elman compensator (14)-(15) as printed (paper 002)"
base: manipulator-rbf-paper
config:
  controller: !ElmanParams {period_s: 0.002}
  sliding: {lam: [2.0, 2.0]}
  robust: {gain: [0.3, 0.3]}
