"""Block diagrams a person can read, from Drake's Graphviz output."""
from __future__ import annotations


def readable_dot(diagram, max_depth: int = 1) -> str:
    return diagram.GetGraphvizString(max_depth=max_depth)
