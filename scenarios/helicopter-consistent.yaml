# The other inertia reading of (67)/(68): the general law (44)/(46) with f and g
# premultiplied by I^-1 (full design, 50 Hz).
diagram: helicopter
base: helicopter-ppc
description: "Helicopter attitude, full design with the consistent (I^-1) law, 50 Hz, 10 s"
config:
  law: !Consistent {}
