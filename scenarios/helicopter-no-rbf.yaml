# Baseline: backstepping + prescribed performance + DOB, no RBF network.
diagram: helicopter
base: helicopter-ppc
description: "Helicopter attitude, DOB only (no RBF network), printed law, 50 Hz, 10 s"
config:
  nn: null
