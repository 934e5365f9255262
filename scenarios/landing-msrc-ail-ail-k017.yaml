# Split-surface sensitivity (spec R15): the Fig. 8 case with the plant's default
# differential-tail roll fraction k = 0.17 instead of 0.36.
diagram: landing
base: landing-msrc-ail-ail
description: "ABNC MSRC two-aileron failure with differential-tail fraction k = 0.17 (sensitivity)"
config:
  plant: {diff_elevator_roll_fraction: 0.17}
