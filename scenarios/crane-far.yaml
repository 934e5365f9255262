# Paper 004's other targets (Sec. 4 text: bridge 1 m, trolley 1 m, rope 3 m).
diagram: crane
base: crane
description: "3-D crane, adaptive HJI + 2 RBF nets, step targets (1, 1, 3) m, 15 N"
duration_s: 20.0
config:
  reference: {target_m: [1.0, 1.0, 3.0]}
