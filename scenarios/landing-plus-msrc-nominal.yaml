# ABNC+ with MSRC (NN1 with five outputs [ail_l, ail_r, el_l, el_r, rdr], Table 3 rows with
# the ABNC+ q-row gain 2.5 per rad/s on each elevator), winds, no failure.
diagram: landing
base: landing-plus-ssrc-nominal
description: "ABNC+ MSRC landing, winds, no failure"
config:
  allocation: msrc
  controller: !Abnc
    nn1: {Lambda: [[60, 0, 0], [-60, 0, 0], [7, -93.75, 0], [-7, -93.75, 0], [0, 0, -5]], Omega: [60, 60, 37.5, 37.5, 5]}
