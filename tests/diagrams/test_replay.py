"""Meshcat replay helper: a recorded run becomes a self-contained HTML page."""
import numpy as np
from pydrake.geometry import Box
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from neuroadapt.diagrams.replay import Replay, ReplayParams, embedded_commands
from neuroadapt.plants.crane import CraneParams, CranePlant


def test_replay_records_the_run_and_returns_a_self_contained_page():
    b = DiagramBuilder()
    crane = b.AddSystem(CranePlant(CraneParams()))
    force = b.AddSystem(ConstantVectorSource([4.0, 2.0, -7.0]))
    b.Connect(force.get_output_port(), crane.GetInputPort("force"))
    replay = Replay(b, crane.GetOutputPort("query"), ReplayParams(fps=20.0))
    diagram = b.Build()
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    crane.set_state(ctx, [0, 0, 1, 0, 0, 0, 0, 0, 0, 0])
    replay.start()
    sim.AdvanceTo(0.5)
    times = np.linspace(0.0, 0.5, 11)
    replay.add_path("marker", Box(0.1, 0.1, 0.1), (0, 1, 0, 1), times,
                    lambda i: RigidTransform([0.1 * i, 0.0, 0.0]))
    html = replay.html()
    assert html.lstrip().lower().startswith("<!doctype html") or "<html" in html[:500].lower()
    # the viewer is inlined (no script fetched from a server) and the animation is in it
    assert "<script src=" not in html.replace(" ", "")
    commands = embedded_commands(html)
    animation = [c for c in commands if b"set_animation" in c]
    assert len(animation) == 1
    for name in (b"bridge", b"trolley", b"payload", b"marker"):
        assert name in animation[0]
    assert len(html) > 100_000
