diagram: manipulator
description: "Two-link arm, Elman compensator (14)-(15) with adaptation gain 1000 (paper 002)"
base: manipulator-elman-paper
config:
  controller: !Elman {gamma: 1000.0}
