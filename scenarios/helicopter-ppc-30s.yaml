# helicopter-ppc over 30 s (paper 003 runs 10 s and 30 s).
diagram: helicopter
base: helicopter-ppc
description: "Helicopter attitude, full design (RBF + DOB), printed law, 50 Hz, 30 s"
duration_s: 30.0
