# ABNC+ (issue 16, beyond paper 000): the ABNC cascade of landing-ssrc-nominal (same three
# stages, growing RBF networks, laws (14), (16)-(18), SSRC) with the stage gains redesigned
# from stated loop bandwidths and the sink-rate flare.  Same plant, actuators, winds,
# shears and pill box.  Design method and measured effect of each change:
# docs/landing.md, "ABNC+".  Tuned on turbulence seeds 100-119 only.
diagram: landing
base: landing-ssrc-nominal
description: "ABNC+ SSRC landing, winds, no failure (issue 16 redesign: stage gains, K4, sink-rate flare)"
config:
  controller: !Abnc
    # q loop 6.3 rad/s: delta_e per rad/s of q error 2.5 (Table 2: 1.85)
    nn1: {Lambda: [[-60, 0, 0], [0, -94.5, 0], [0, 0, -5]]}
    # alpha loop: q_d per rad of alpha error 2.0 (Table 2: 3.57) behind a 20 rad/s filter
    # (Table 2: 7 rad/s), so that it is well damped under the q loop
    nn2: {Lambda: [[18, 0, 0], [0, 40, 0], [0, 0, -1]], Omega: [13.5, 20.0, 1.0]}
    # flight-path loop: alpha_d per rad of gamma error 2.0 (Table 2: 0.94), v8 at 3 1/s:
    # the fastest gamma loop that stays damped (>= 0.35) with one elevator failed
    # (docs/landing.md; 3.0 oscillated in the flare with the elevator failures);
    # speed loop: throttle per m/s 0.1 (Table 2: 0.2)
    nn3: {Lambda: [[12, 0, 0], [0, 32, 0], [0, 0, 0.5]], Gamma: [5.0, 3.0, 5.0]}
  integral_gain: {nn3: [0.05, 0.30, 0.05]}   # gamma integral 0.3 1/s (Table 2 reading R4: 0.1)
  outer: {Gamma_h: 0.4}                      # glide-slope loop 0.4 1/s (R9: 0.2)
  trajectory: {flare: !SinkRateFlare {sink_mps: 0.7, lead_s: 0.7, trigger_height_m: 9.0}}
