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

Headless: ``Meshcat`` opens a local websocket port (127.0.0.1) only; nothing is sent
while recording (``set_transforms_while_recording = False``).  One ``Meshcat``
is created per replay.
"""

import logging
from dataclasses import dataclass
from typing import Callable, Optional, Sequence

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.math import RigidTransform
from pydrake.systems.framework import DiagramBuilder, OutputPort

from neuroadapt.params import check_positive, validated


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

    def look_at(self, camera_m: Sequence[float], target_m: Sequence[float]) -> None:
        """Initial camera of the page: at ``camera_m`` looking at ``target_m`` (world, m)."""
        self.meshcat.SetCameraPose(np.asarray(camera_m, dtype=float),
                                   np.asarray(target_m, dtype=float))

    def start(self) -> None:
        """Start recording (call before the simulation, e.g. in set_initial_conditions)."""
        self.visualizer.DeleteRecording()
        self.visualizer.StartRecording(set_transforms_while_recording=False)
        self._recording = True

    def add_path(self, path: str, shape, rgba: Sequence[float], times: np.ndarray,
                 poses: Callable[[int], RigidTransform]) -> None:
        """Add ``shape`` at meshcat ``path`` with pose ``poses(i)`` at ``times[i]``
        (seconds): one keyframe per sample, on the recording's frame grid."""
        from pydrake.geometry import Rgba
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

    def html(self) -> str:
        """Stop recording, publish the animation, return the self-contained page."""
        if self._recording:
            self.visualizer.StopRecording()
            self._recording = False
        self.visualizer.PublishRecording()
        return self.meshcat.StaticHtml()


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
