# NDI+ (issue 16): the NDI baseline of landing-ndi-nominal with the ABNC+ guidance and flare
# (K4 Gamma_h 0.4, the sink-rate flare at 9 m aiming at 0.7 m/s), so that ABNC+ and NDI+
# differ in the controller only.  The flare lead follows the same rule as ABNC+'s (the lag
# of the loop that follows gamma_d): the NDI's K3 feeds the command's rate forward, so its
# flight-path loop has no lag to preview and the lead is 0 (as for the NDI's time flare).
diagram: landing
base: landing-ndi-nominal
description: "NDI+ SSRC landing, winds, no failure (NDI with the ABNC+ guidance and flare)"
config:
  outer: {Gamma_h: 0.4}
  trajectory: {flare: !SinkRateFlare {sink_mps: 0.7, lead_s: 0.0, trigger_height_m: 9.0}}
