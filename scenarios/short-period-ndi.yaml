# Baseline: the same stages, delays and actuators with the exact linear inverses of
# the nominal model in place of NN2 and NN1.
diagram: short_period_abnc
description: "NDI baseline: exact linear inverse of the nominal model in place of NN1, NN2; same failure"
base: short-period
config:
  controller: !Ndi {}
