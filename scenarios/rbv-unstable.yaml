# S3 (spec Section 6): the thesis' CG, x_cg = 4.467 m aft of the moment reference, in plant
# and controller model: the bare airframe is pitch-unstable (+1.27 1/s at the start).
# Pitch moment limit raised to 8 MN m; with the +30 % moment perturbation (AC7).
diagram: rbv
description: "RBV S3: statically unstable vehicle (x_cg 4.467 m), +30 % moment perturbation, NN"
base: rbv-plus30
config:
  plant: {x_cg_m: 4.467}
  rcs: {max_moment_Nm: [1.5e+6, 8.0e+6, 3.0e+6]}
