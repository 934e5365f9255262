"""F-16-class six-degree-of-freedom aircraft (Stevens & Lewis Appendix A model).

Modules: ``data`` (tables, mass, geometry), ``atmosphere`` (S&L ADC), ``model``
(pure ``derivatives(x, u, wind_ned, params)``), ``plant`` (Drake LeafSystem
``F16Plant``), ``trim``, ``linearize``.  See docs/f16.md.
"""
from neuroadapt.plants.f16.model import (CONTROL_NAMES, N_CONTROL, N_STATE, STATE_NAMES,  # noqa: F401
                              F16Params, derivatives)
