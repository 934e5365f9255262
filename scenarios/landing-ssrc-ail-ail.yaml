# Negative control (paper 000 Sec. II.F: SSRC "will not work for the case of two
# similar control surface failures"): the Fig. 8 failures with SSRC.
diagram: landing
base: landing-ssrc-nominal
description: "ABNC SSRC landing, both ailerons failed (negative control, Sec. II.F: expected to fail)"
config:
  failures:
    - {surface: 2, time_s: 8.0, mode: hardover, position_deg: 8.0}
    - {surface: 3, time_s: 8.0, mode: hardover, position_deg: -10.0}
