"""Building a closed loop: named systems, named logs, divergence monitors, events.

``LoopBuilder`` wraps a ``DiagramBuilder``.  Every diagram module uses it, so the
logging, the labels of the logged signals, the divergence monitors and the event
markers are declared once, as data, in the place where the loop is wired:

    lb = LoopBuilder("short_period_abnc")
    plant = lb.add(ShortPeriodPlant(p), "aircraft")
    lb.connect(plant.GetOutputPort("state"), stage.GetInputPort("measured"))
    lb.log("aircraft", plant.GetOutputPort("state"), ["alpha [rad]", "q [rad/s]"], 0.02)
    lb.monitor(plant.GetOutputPort("state"), 0, -1.57, 1.57, "angle of attack alpha [rad]")
    lb.event(300.0, "left elevator hardover -10 deg")
    closed_loop = lb.build(systems={"aircraft": plant})

The runner (``neuroadapt.scenarios.simulation``) reads the ``ClosedLoop``: it
evaluates the monitors and stop conditions between simulation chunks, collects
the logs with their labels and passes the events to the metrics and plots.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional, Sequence

from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort, System
from pydrake.systems.primitives import LogVectorOutput, VectorLogSink

from neuroadapt.params import fmt

LOG_PREFIX = "log_"


@dataclass(frozen=True)
class Monitor:
    """A divergence monitor: ``lo <= port[index] <= hi`` must hold.

    ``what`` names the signal with its unit ("angle of attack alpha [rad]"); it is
    the start of the reason a run that leaves the envelope reports.
    """

    port: OutputPort
    index: int
    lo: float
    hi: float
    what: str

    def violation(self, root_context: Context) -> Optional[str]:
        system = self.port.get_system()
        value = float(self.port.Eval(system.GetMyContextFromRoot(root_context))[self.index])
        if not math.isfinite(value):
            return f"{self.what} is not finite ({fmt(value)})"
        if value < self.lo or value > self.hi:
            return (f"{self.what} left its envelope [{fmt(self.lo)}, {fmt(self.hi)}]: "
                    f"{fmt(round(value, 6))}")
        return None


@dataclass(frozen=True)
class Event:
    """Something that happens at a known time (a failure, a command step)."""

    time_s: float
    label: str


@dataclass
class ClosedLoop:
    """A built closed loop and what the runner and a caller need of it.

    Attributes
    ----------
    diagram : the Drake Diagram (every subsystem has a readable name).
    loggers : name -> VectorLogSink.
    signals : logger name -> column labels with units (``"alpha [rad]"``).
    systems : name -> subsystem a caller may want to reach (plant, networks, ...).
    set_initial_conditions : optional ``f(root_context)`` run once before simulating.
    monitors : divergence monitors (a run that leaves one stops as ``diverged``).
    stops : ``f(root_context) -> str | None``; a string ends the run with status ok
        (a landing's touchdown) and becomes the run's ``reason``.
    events : known events (failures), for plot markers and metric windows.
    port_labels : system name -> (input labels, output labels) for the drawing.
    logged : logger key -> "system.port" it records.
    """

    diagram: Diagram
    loggers: dict[str, VectorLogSink]
    signals: dict[str, list[str]]
    systems: dict[str, System] = field(default_factory=dict)
    set_initial_conditions: Optional[Callable[[Context], None]] = None
    monitors: list[Monitor] = field(default_factory=list)
    stops: list[Callable[[Context], Optional[str]]] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    port_labels: dict[str, tuple] = field(default_factory=dict)
    logged: dict[str, str] = field(default_factory=dict)

    def dot(self, max_depth: int = 1) -> str:
        """The block diagram as Graphviz text (``neuroadapt.diagrams.graphviz``)."""
        from neuroadapt.diagrams.graphviz import readable_dot
        return readable_dot(self.diagram, max_depth, self.port_labels, self.logged)

    def monitor(self, root_context: Context) -> Optional[str]:
        """The first monitor violation, or None."""
        for env in self.monitors:
            msg = env.violation(root_context)
            if msg:
                return msg
        return None

    def stop_reason(self, root_context: Context) -> Optional[str]:
        for stop in self.stops:
            msg = stop(root_context)
            if msg:
                return msg
        return None


class LoopBuilder:
    """A DiagramBuilder with named logs, divergence monitors and events (module docstring)."""

    def __init__(self, name: str):
        self.name = name
        self.builder = DiagramBuilder()
        self._loggers: dict[str, VectorLogSink] = {}
        self._signals: dict[str, list[str]] = {}
        self._monitors: list[Monitor] = []
        self._stops: list = []
        self._events: list[Event] = []
        self._port_labels: dict[str, tuple] = {}
        self._logged: dict[str, str] = {}

    def add(self, system, name: Optional[str] = None, inputs: Optional[Sequence[str]] = None,
            outputs: Optional[Sequence[str]] = None):
        """Add ``system`` under ``name`` (default: the system's own name); returns it.

        ``inputs`` / ``outputs`` label its ports in the block diagram (for Drake
        primitives whose ports are ``u0``, ``y0``: a demux's ``alpha``, ``q``).
        """
        if name is not None:
            system.set_name(name)
        elif not system.get_name():
            raise ValueError(f"{type(system).__name__}: every system in a loop needs a name")
        for what, labels, n in (("inputs", inputs, system.num_input_ports()),
                                ("outputs", outputs, system.num_output_ports())):
            if labels is not None and len(labels) != n:
                raise ValueError(f"{system.get_name()}: {len(labels)} {what} labels for {n} ports")
        if inputs is not None or outputs is not None:
            self._port_labels[system.get_name()] = (list(inputs or []) or None,
                                                    list(outputs or []) or None)
        return self.builder.AddSystem(system)

    def connect(self, src, dst) -> None:
        self.builder.Connect(src, dst)

    def log(self, key: str, port: OutputPort, labels: Sequence[str], period_s: float) -> VectorLogSink:
        """Log ``port`` every ``period_s`` under ``key``; ``labels`` name each element
        with its unit (``"alpha [rad]"``)."""
        if key in self._loggers:
            raise ValueError(f"log {key!r}: declared twice")
        labels = list(labels)
        if len(labels) != port.size():
            raise ValueError(f"log {key!r}: {len(labels)} labels for a port of size {port.size()}")
        if not period_s > 0:
            raise ValueError(f"log {key!r}: period must be > 0 (got {fmt(period_s)})")
        sink = LogVectorOutput(port, self.builder, period_s)
        sink.set_name(LOG_PREFIX + key)
        self._loggers[key] = sink
        self._signals[key] = labels
        self._logged[key] = f"{port.get_system().get_name()}.{port.get_name()} every {fmt(period_s)} s"
        return sink

    def monitor(self, port: OutputPort, index: int, lo: float, hi: float, what: str) -> None:
        """Stop the run as diverged when ``port[index]`` leaves ``[lo, hi]``."""
        if not 0 <= index < port.size():
            raise ValueError(f"monitor {what!r}: index {index} outside a port of size {port.size()}")
        self._monitors.append(Monitor(port, index, lo, hi, what))

    def stop_when(self, condition: Callable[[Context], Optional[str]]) -> None:
        """End the run (status ok) when ``condition(root_context)`` returns a reason."""
        self._stops.append(condition)

    def event(self, time_s: float, label: str) -> None:
        self._events.append(Event(float(time_s), label))

    def build(self, systems: Optional[dict] = None,
              set_initial_conditions: Optional[Callable[[Context], None]] = None) -> ClosedLoop:
        diagram = self.builder.Build()
        diagram.set_name(self.name)
        return ClosedLoop(diagram=diagram, loggers=dict(self._loggers),
                          signals=dict(self._signals), systems=dict(systems or {}),
                          set_initial_conditions=set_initial_conditions,
                          monitors=list(self._monitors), stops=list(self._stops),
                          events=sorted(self._events, key=lambda e: e.time_s),
                          port_labels=dict(self._port_labels), logged=dict(self._logged))
