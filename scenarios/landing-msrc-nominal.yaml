# Paper 000 Fig. 7 normal case: MSRC (NN1 with five outputs, Table 3 rows read as
# [ail_l, ail_r, el_l, el_r, rdr], spec R8), winds, no failure.
diagram: landing
base: landing-ssrc-nominal
description: "ABNC MSRC landing, winds, no failure (paper 000 Fig. 7, normal case)"
config:
  allocation: msrc
  controller: !Abnc
    nn1: {Lambda: [[60, 0, 0], [-60, 0, 0], [7, -70, 0], [-7, -70, 0], [0, 0, -5]], Omega: [60, 60, 37.5, 37.5, 5]}   # Table 3
    nn3: {Lambda: [[12, 0, 0], [0, 15, 0], [0, 0, 1.5]]}   # Table 3's NN3 (Lambda_V 1.5)
