diagram: manipulator
description: "Two-link arm, nominal-model controller with the 60 % wrong model (paper 002 baseline)"
base: manipulator-rbf-paper
config:
  controller: !Nominal {}
