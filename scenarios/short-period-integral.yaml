# The short-period ABNC with the integral error term the paper mentions (Sec. II.E end)
# but does not write out: e_eff = e + k_I * integral(e) on the alpha stage.
diagram: short_period_abnc
description: "ABNC with integral error term (k_I = 0.5 1/s) on the alpha stage, same failure"
base: short-period
config:
  integral_gain: 0.5
