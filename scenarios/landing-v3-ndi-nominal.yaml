# NDI+ v3 (issue 21): NDI+ (landing-plus-ndi-nominal: the ABNC+ sink-rate flare with lead 0)
# unchanged, with a name beside ABNC+ v3: the guidance is the same as ABNC+ v3's.  The energy, gust-lift and turn feed-forwards are not added: the K3
# inverse already contains them (thrust and lift at the measured airspeed for gamma_d, and
# the rate of chi_d), docs/landing.md, "Landing v3".
diagram: landing
base: landing-plus-ndi-nominal
description: "NDI+ v3 SSRC landing, winds, no failure (NDI with the ABNC+ v3 path and flare)"
config:
  trajectory: {}
