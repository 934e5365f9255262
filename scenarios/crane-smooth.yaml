# Remedy for the swing: a minimum-jerk reference per axis fed forward (position, velocity,
# acceleration), its duration set by a peak-acceleration bound (0.2 m/s^2 on x and y:
# quasi-static swing about atan(0.2 / 9.8) = 1.2 deg; 0.3 m/s^2 on the hoist).
diagram: crane
base: crane
description: "3-D crane, adaptive HJI + 2 RBF nets, minimum-jerk reference to (1, 0.5, 1.5) m, 15 N"
config:
  reference: {profile: !MinJerk {max_accel_m_s2: [0.2, 0.2, 0.3]}}
