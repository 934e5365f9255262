# Baseline: backstepping + prescribed performance + RBF network, no disturbance observer.
diagram: helicopter
base: helicopter-ppc
description: "Helicopter attitude, RBF only (no DOB), printed law, 50 Hz, 10 s"
config:
  dob: null
