"""3-D replay of a run: Drake's Meshcat visualiser records the animation and the
run ends with a self-contained HTML page (``Meshcat.StaticHtml``: the three.js /
meshcat viewer and every frame inlined, no network, no server needed to view it).

Usage in a diagram module (a builder that holds a SceneGraph, e.g. one made by
``AddMultibodyPlantSceneGraph``; ``query_port`` is the SceneGraph's query output or
an exported copy of it):

    replay = add_replay(lb.builder, plant.GetOutputPort("query"), ReplayParams())
    ...                                   # simulate; the visualiser records every frame
    html = replay.html()                  # in the family's after_run:
    data.files["replay.html"] = html      #   written beside the other artifacts

``Replay.add_path(...)`` adds objects that are not SceneGraph geometry (a crane's rope,
whose length changes) to the same recording, with one pose per recorded frame.
``Replay.add_marker`` (a fixed point: the crane's target) and ``add_moving_marker`` (a
point that moves, with its trail: the arm's reference) draw what the machine should
reach; the page's legend names them.  ``Replay.frame(lo, hi)`` points the camera so that
the box [lo, hi] (the machine and its workspace) fills the view.

The page (``Replay.html``): its title is the run's (``retitle(html, scenario)``, used by
the artifacts writer), the animation's time controls (play, pause, the time slider) are
open at the right without opening a menu, a small legend at the top left names the
markers, and the page holds no external URL (the viewer's few web links, never fetched
offline, are neutralised).

Headless: ``Meshcat`` opens a local websocket port (127.0.0.1) only; nothing is sent
while recording (``set_transforms_while_recording = False``).  One ``Meshcat``
is created per replay.
"""

import html as html_lib
import json
import logging
import math
import re
from dataclasses import dataclass
from typing import Callable, Optional, Sequence

import numpy as np
from pydrake.geometry import (Cylinder, Meshcat, MeshcatParams, MeshcatVisualizer,
                             MeshcatVisualizerParams, Rgba, Role, Sphere)
from pydrake.math import RigidTransform
from pydrake.systems.framework import DiagramBuilder, OutputPort

from neuroadapt.params import check_positive, validated


FOV_DEG = 75.0                            # the Meshcat viewer's vertical field of view
TARGET_RGBA = (0.1, 0.75, 0.25, 0.45)     # translucent: the machine shows through
_TITLE_ID = "neuroadapt-replay-title"
# web links inside the inlined viewer (WebXR controller models, help texts): never
# fetched when the page is opened from a file, removed so that the page names no server
_URL = re.compile(r"https?://(?!www\.w3\.org/)[^\s\"'<>)`]+")



@dataclass
class ReplayParams:
    """fps : recorded frames per second [1/s] (the visualiser's publish rate)."""

    fps: float = 30.0

    def check(self) -> None:
        check_positive("fps", self.fps)


class Replay:
    """A Meshcat visualiser that records a run (see module docstring)."""

    def __init__(self, builder: DiagramBuilder, query_port: OutputPort,
                 params: ReplayParams = ReplayParams(), prefix: str = "replay"):
        self.params = validated(params)
        drake_log = logging.getLogger("drake")
        level = drake_log.level
        drake_log.setLevel(logging.WARNING)    # no "Meshcat listening ..." line: runs print nothing
        try:
            self.meshcat = Meshcat(MeshcatParams(host="localhost"))
        finally:
            drake_log.setLevel(level)
        vis = MeshcatVisualizerParams()
        vis.publish_period = 1.0 / self.params.fps
        vis.role = Role.kIllustration
        vis.prefix = prefix
        self.prefix = prefix
        self.visualizer = MeshcatVisualizer.AddToBuilder(builder, query_port, self.meshcat, vis)
        self.visualizer.set_name("meshcat_replay")
        self._recording = False
        self._extra: list[tuple[str, Callable]] = []
        self._markers: list[tuple[str, Sequence[float]]] = []     # legend: label, rgba
        self._target_m: Optional[np.ndarray] = None

    def look_at(self, camera_m: Sequence[float], target_m: Sequence[float]) -> None:
        """Initial camera of the page: at ``camera_m`` looking at ``target_m`` (world, m)."""
        self._target_m = np.asarray(target_m, dtype=float)
        self.meshcat.SetCameraPose(np.asarray(camera_m, dtype=float), self._target_m)

    def frame(self, lo_m: Sequence[float], hi_m: Sequence[float],
              view_from: Sequence[float] = (-1.0, -1.6, 1.3), fill: float = 1.0) -> None:
        """Point the camera at the centre of the box [lo_m, hi_m] (world, m) from the
        direction ``view_from``, at the distance where the box's bounding sphere spans
        ``fill`` of the view's height (the viewer's 75 deg vertical field of view)."""
        lo, hi = np.asarray(lo_m, dtype=float), np.asarray(hi_m, dtype=float)
        centre = 0.5 * (lo + hi)
        radius = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3)
        u = np.asarray(view_from, dtype=float)
        u = u / np.linalg.norm(u)
        dist = radius / math.tan(math.radians(FOV_DEG) / 2.0) / fill
        self.look_at(centre + dist * u, centre)

    def add_marker(self, name: str, label: str, position_m: Sequence[float],
                   radius_m: float = 0.14, rgba: Sequence[float] = TARGET_RGBA) -> None:
        """A fixed sphere at ``position_m`` (world, m), named ``label`` in the legend."""
        path = f"markers/{name}"
        self.meshcat.SetObject(path, Sphere(radius_m), Rgba(*rgba))
        self.meshcat.SetTransform(path, RigidTransform(np.asarray(position_m, dtype=float)))
        self._markers.append((label, tuple(rgba)))

    def add_moving_marker(self, name: str, label: str, times: np.ndarray,
                          positions_m: np.ndarray, radius_m: float = 0.05,
                          rgba: Sequence[float] = TARGET_RGBA, trail_points: int = 60) -> None:
        """A sphere that follows ``positions_m[i]`` (world, m) at ``times[i]`` (s), and
        its trail (``trail_points`` small fixed dots along the whole path)."""
        pts = np.asarray(positions_m, dtype=float)
        self.add_path(f"markers/{name}", Sphere(radius_m), rgba, times,
                      lambda i: RigidTransform(pts[i]))
        dot = (rgba[0], rgba[1], rgba[2], 0.5 * rgba[3])
        for k, i in enumerate(np.linspace(0, len(pts) - 1, min(trail_points, len(pts))).astype(int)):
            path = f"markers/{name}_trail/{k:03d}"
            self.meshcat.SetObject(path, Sphere(0.3 * radius_m), Rgba(*dot))
            self.meshcat.SetTransform(path, RigidTransform(pts[i]))
        self._markers.append((label, tuple(rgba)))

    def start(self) -> None:
        """Start recording (call before the simulation, e.g. in set_initial_conditions)."""
        self.visualizer.DeleteRecording()
        self.visualizer.StartRecording(set_transforms_while_recording=False)
        self._recording = True

    def add_path(self, path: str, shape, rgba: Sequence[float], times: np.ndarray,
                 poses: Callable[[int], RigidTransform]) -> None:
        """Add ``shape`` at meshcat ``path`` with pose ``poses(i)`` at ``times[i]``
        (seconds): one keyframe per sample, on the recording's frame grid."""
        self.meshcat.SetObject(path, shape, Rgba(*rgba))
        anim = self.visualizer.get_mutable_recording()
        fps = self.params.fps
        last = -1
        for i, t in enumerate(np.asarray(times, dtype=float)):
            frame = int(round(t * fps))
            if frame == last:
                continue
            last = frame
            anim.SetTransform(frame, path, poses(i))

    def html(self, title: str = "3-D replay") -> str:
        """Stop recording, publish the animation, return the self-contained page
        (module docstring: title, time controls, legend, offline)."""
        if self._recording:
            self.visualizer.StopRecording()
            self._recording = False
        self.visualizer.PublishRecording()
        return _page(self.meshcat.StaticHtml(), title, self._markers, self._target_m)


def _css_rgba(rgba) -> str:
    r, g, b, a = rgba
    return f"rgba({round(255 * r)}, {round(255 * g)}, {round(255 * b)}, {max(a, 0.6):.2f})"


def _page(page: str, title: str, markers, target_m) -> str:
    page = _URL.sub("offline-link-removed", page)
    items = "".join(f'<li><span style="color:{_css_rgba(rgba)}">&#9679;</span> '
                    f'{html_lib.escape(label)}</li>' for label, rgba in markers)
    legend = (f'<div style="position:fixed;left:10px;top:8px;font:13px Helvetica,Arial,sans-serif;'
              f'background:rgba(255,255,255,0.8);padding:6px 10px;border-radius:4px;z-index:10">'
              f'<b id="{_TITLE_ID}" style="font-size:15px">{html_lib.escape(title)}</b>'
              f'<ul style="margin:4px 0 0 0;padding-left:16px">{items}'
              f'<li>time: play, pause and the time slider under <i>Animations</i>, at the right'
              f'</li><li>drag to turn, scroll to zoom</li></ul></div>')
    # three.js is y-up: a world point (x, y, z) is (x, z, -y) in the viewer
    target = (json.dumps([float(target_m[0]), float(target_m[2]), -float(target_m[1])])
              if target_m is not None else "null")
    script = f"""<script>
(function () {{
  function setup() {{
    if (typeof viewer === "undefined") return;
    var target = {target};
    if (target) {{ viewer.set_camera_target(target); viewer.controls.update(); }}
    viewer.gui.open();
    for (var name in viewer.gui.__folders) {{
      var f = viewer.gui.__folders[name];
      if (name === "Animations") f.open(); else f.close();
    }}
    viewer.set_dirty && viewer.set_dirty();
  }}
  window.addEventListener("load", function () {{
    setup(); setTimeout(setup, 300); setTimeout(setup, 1500);
  }});
}})();
</script>"""
    page = retitle(page, title)
    head, body_end, tail = page.rpartition("</body>")
    return head + legend + script + "\n" + body_end + tail if body_end else page + legend + script


def retitle(page: str, title: str) -> str:
    """``page`` (a replay page) with its title and legend heading set to ``title``."""
    t = html_lib.escape(title)
    page = re.sub(r"<title>.*?</title>", lambda m: f"<title>{t}</title>", page, count=1,
                  flags=re.S)
    return re.sub(rf'(<b id="{_TITLE_ID}"[^>]*>).*?(</b>)', lambda m: m.group(1) + t + m.group(2),
                  page, count=1, flags=re.S)


def embedded_commands(html: str) -> list[bytes]:
    """The Meshcat commands inlined in a StaticHtml page (msgpack bytes, one per
    command; they are embedded as base64 ``data:`` URIs).  For tests and checks: a
    recorded page holds a ``set_animation`` command naming every animated path."""
    import base64
    import re
    out = []
    for m in re.finditer(r'data:application/octet-binary;base64,([A-Za-z0-9+/=]+)', html):
        out.append(base64.b64decode(m.group(1)))
    return out
