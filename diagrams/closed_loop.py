"""The object every ``diagrams/<name>.py`` ``build(config)`` returns."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Optional

from pydrake.systems.framework import Context, Diagram, System
from pydrake.systems.primitives import VectorLogSink


@dataclass
class ClosedLoop:
    """A built closed loop and the handles a caller may want.

    Attributes
    ----------
    diagram : the Drake Diagram (every subsystem has a readable name).
    loggers : name -> VectorLogSink (from ``LogVectorOutput``).
    signals : logger name -> column labels, each with its unit, e.g.
        ``["alpha [rad]", "q [rad/s]"]``; ``len(signals[k])`` equals the logged size.
    systems : name -> subsystem a caller may want to reach (plant, networks, ...).
    set_initial_conditions : optional ``f(diagram_context)`` run once before simulation.
    monitor : optional ``f(diagram_context) -> str | None``; a string is the reason the
        run diverged (non-finite or out-of-envelope state) and stops the simulation.
    """

    diagram: Diagram
    loggers: dict[str, VectorLogSink]
    signals: dict[str, list[str]]
    systems: dict[str, System] = field(default_factory=dict)
    set_initial_conditions: Optional[Callable[[Context], None]] = None
    monitor: Optional[Callable[[Context], Optional[str]]] = None
