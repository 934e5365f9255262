# Paper 000 Fig. 8: MSRC, left aileron +8 deg and right aileron -10 deg at 8 s.
diagram: landing
base: landing-msrc-nominal
description: "ABNC MSRC landing, left aileron +8 deg + right aileron -10 deg at 8 s (paper 000 Fig. 8)"
config:
  failures:
    - {surface: 2, time_s: 8.0, mode: hardover, position_deg: 8.0}
    - {surface: 3, time_s: 8.0, mode: hardover, position_deg: -10.0}
