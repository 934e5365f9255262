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


def _recorded_page(**frame):
    """A short crane replay with a fixed and a moving marker, framed on a box."""
    b = DiagramBuilder()
    crane = b.AddSystem(CranePlant(CraneParams()))
    force = b.AddSystem(ConstantVectorSource([4.0, 2.0, -7.0]))
    b.Connect(force.get_output_port(), crane.GetInputPort("force"))
    replay = Replay(b, crane.GetOutputPort("query"), ReplayParams(fps=20.0))
    replay.add_marker("target", "payload target", [1.0, 0.5, 2.5])
    replay.frame([-0.5, -1.0, 2.0], [1.5, 1.0, 4.0], **frame)
    diagram = b.Build()
    sim = Simulator(diagram)
    crane.set_state(sim.get_mutable_context(), [0, 0, 1, 0, 0, 0, 0, 0, 0, 0])
    replay.start()
    sim.AdvanceTo(0.3)
    t = np.linspace(0.0, 0.3, 7)
    replay.add_moving_marker("reference", "reference path", t,
                             np.column_stack([t, 0 * t, 0 * t + 3.0]), trail_points=4)
    return replay, replay.html()


def test_page_is_titled_offline_and_opens_the_time_controls():
    from neuroadapt.diagrams.replay import retitle
    import re
    _, page = _recorded_page()
    assert "Drake MeshCat" not in page
    page = retitle(page, "crane-far: 3-D replay")
    assert "<title>crane-far: 3-D replay</title>" in page
    assert 'id="neuroadapt-replay-title" style="font-size:15px">crane-far: 3-D replay</b>' in page
    # no server named anywhere (the XHTML namespace is an identifier, never fetched)
    urls = set(re.findall(r"https?://[^\s\"'<>)`]+", page))
    assert urls <= {"http://www.w3.org/1999/xhtml"}, urls
    # the Animations folder (play, pause, time) is opened by the page itself
    assert 'name === "Animations"' in page and "viewer.gui.open()" in page
    # the legend names both markers
    assert "payload target" in page and "reference path" in page


def test_markers_are_drawn_and_the_moving_one_is_animated():
    _, page = _recorded_page()
    commands = embedded_commands(page)
    assert any(b"markers/target" in c and b"set_object" in c for c in commands)
    trail = [c for c in commands if b"markers/reference_trail/" in c and b"set_object" in c]
    assert len(trail) == 4
    animation = [c for c in commands if b"set_animation" in c]
    assert len(animation) == 1 and b"markers/reference" in animation[0]


def test_frame_puts_the_box_in_view():
    import math
    from neuroadapt.diagrams.replay import FOV_DEG
    replay, page = _recorded_page(view_from=(0.0, -1.0, 0.0), fill=1.0)
    # camera on the -y side of the box centre (0.5, 0, 3), at r / tan(fov / 2)
    r = 0.5 * math.sqrt(2.0 ** 2 + 2.0 ** 2 + 2.0 ** 2)
    d = r / math.tan(math.radians(FOV_DEG) / 2.0)
    assert np.allclose(replay._target_m, [0.5, 0.0, 3.0])
    # the viewer is y-up: the target goes into the page as (x, z, -y)
    assert "var target = [0.5, 3.0, -0.0];" in page or "var target = [0.5, 3.0, 0.0];" in page
    camera = [c for c in embedded_commands(page) if b"/Cameras/default/rotated/<object>" in c]
    assert camera, "camera position stored in the page"
    import struct
    raw = camera[-1]
    k = raw.index(b"\x93") + 1                           # msgpack array of 3 float64
    xyz = [struct.unpack(">d", raw[k + 1 + 9 * i:k + 9 + 9 * i])[0] for i in range(3)]
    assert np.allclose(xyz, [0.5, 3.0, d], atol=1e-9), (xyz, d)
