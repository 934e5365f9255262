# ABNC+ v3 (issue 21, beyond paper 000): ABNC+ of issue 16 (landing-plus-ssrc-nominal: the
# same three stages, growing RBF networks, laws (14), (16)-(18), SSRC and stage gains) with
# the guidance side redesigned, each change measured on the tuning seeds 100-119
# (docs/landing.md, "Landing v3"):
# (b) energy: the thrust feed-forward (systems/landing/energy.py, E2) and NN3's speed loop on
#     the inertial speed (a body-x gust no longer drives the throttle);
# (c) the aim-point flare (!AimPointFlare) was measured and dropped: x within 7-40 m (std) of
#     its aim, but hard landings (sink 1.1-3.0 m/s); the flare stays ABNC+'s sink-rate flare;
# (d) the constant-lift alpha feed-forward from the measured airspeed (E3);
# (f) the turn feed-forward (E4) with a 23.9 deg turn and a 30 deg bank limit was measured and
#     dropped: on the tuning seeds it lost the MSRC two-aileron case (0 of 6, 12 km off the path).
diagram: landing
base: landing-plus-ssrc-nominal
description: "ABNC+ v3 SSRC landing, winds, no failure (issue 21: energy loop, gust lift)"
config:
  controller: !Abnc {speed_signal: inertial}
  feedforward: {thrust: true, gust_lift: true}
