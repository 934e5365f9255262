# F-16 plant (Stevens & Lewis Appendix A model, docs/f16.md): trims of the approach
# conditions at 83 m/s, 600 m (level, coordinated turn at 40 deg bank, glides at -3 and
# -6 deg), the short-period (alpha, q) model next to the paper's Sec. II.E model, and an
# open-loop flight from level trim with a +-1 deg elevator doublet.  Every config value
# is the code default (diagrams/f16_open_loop.py): the flight uses a statically stable
# c.g. (0.25); the reference short-period model the plant's default c.g. 0.335
# (pitch-unstable, eigenvalues about +0.20 and -1.45).
diagram: f16_open_loop
description: "F-16: approach trim table, short-period model vs paper, 60 s open-loop elevator doublet"
duration_s: 60.0            # the doublet at 5-7 s and 53 s of the open-loop response after it
