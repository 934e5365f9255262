# NDI+ v3 (issue 21): NDI+ (landing-plus-ndi-nominal) with the same guidance as ABNC+ v3: the
# aim-point flare (lead 0 as before: the NDI's K3 feeds the command's rate forward;
# height-error stiffness 0.8 1/s, the K3 gamma bandwidth Gamma_k3[1]), the 23.9 deg turn and
# the 30 deg bank limit.  The energy, gust-lift and turn feed-forwards are not added: the K3
# inverse already contains them (thrust and lift at the measured airspeed for gamma_d, and
# the rate of chi_d), docs/landing.md, "Landing v3".
diagram: landing
base: landing-plus-ndi-nominal
description: "NDI+ v3 SSRC landing, winds, no failure (NDI with the ABNC+ v3 guidance and flare)"
config:
  trajectory:
    turn_bank_deg: 23.9
    flare: !AimPointFlare {sink_mps: 0.7, lead_s: 0.0, trigger_height_m: 9.0, aim_x_m: 200.0, k_1_s: 0.8}
  command_limits: {mu_deg: 30.0}
