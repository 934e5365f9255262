diagram: manipulator
description: "Two-link arm, adaptive RBF law (28)/(33) + reference prefilter (paper 002)"
base: manipulator-rbf-paper
config:
  reference: {prefilter_rate_per_s: 2.0}
