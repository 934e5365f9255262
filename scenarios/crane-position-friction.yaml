# The printed friction reading D = 3 sgn(q) on x, y, l (a position-dependent bias)
# instead of Coulomb friction 3 sgn(velocity).
diagram: crane
base: crane
description: "3-D crane, adaptive HJI + 2 RBF nets, printed friction 3 sgn(q), step targets (1, 0.5, 1.5) m"
config:
  friction: !PositionSign {}
