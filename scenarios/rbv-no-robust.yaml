# Ablation (spec 4.7): the network without the robust term (v_rb = 0), +30 %.
diagram: rbv
description: "RBV S1 +30 % moments: SHL network without the robust term (ablation)"
base: rbv-plus30
config:
  controller: !Nn {robust_term: null}
