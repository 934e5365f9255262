# Baseline: prescribed-performance backstepping alone (no RBF network, no DOB).
diagram: helicopter
base: helicopter-ppc
description: "Helicopter attitude, backstepping without RBF and without DOB, printed law, 50 Hz, 10 s"
config:
  nn: null
  dob: null
