# Paper 000 Fig. 7: MSRC with the failures of Fig. 6.
diagram: landing
base: landing-msrc-nominal
description: "ABNC MSRC landing, left elevator -8 deg at 10 s + left aileron +8 deg at 8 s (paper 000 Fig. 7)"
config:
  failures:
    - {surface: 0, time_s: 10.0, mode: hardover, position_deg: -8.0}
    - {surface: 2, time_s: 8.0, mode: hardover, position_deg: 8.0}
