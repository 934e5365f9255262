"""Family name (a scenario's ``diagram:`` key) -> module that defines ``FAMILY``.

Imported lazily so that ``neuroadapt list`` stays fast.
"""
FAMILY_MODULES = {
    "short_period_abnc": "neuroadapt.scenarios.short_period",
    "f16_open_loop": "neuroadapt.scenarios.f16",
    "manipulator": "neuroadapt.scenarios.manipulator",
}
