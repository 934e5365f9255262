"""campaigns/gallery/figures.py: ablation statistics and charts, overlays from timeseries.npz."""
import numpy as np
import pytest

from neuroadapt.campaigns.gallery import figures
from neuroadapt.campaigns.gallery.claims import Overlay, Signal

TABLE = [{"controller": "full", "status": "ok", "m": 1.0}, {"controller": "full", "status": "ok", "m": 3.0},
         {"controller": "full", "status": "diverged", "m": None},
         {"controller": "none", "status": "ok", "m": 2.0}, {"controller": "none", "status": "ok", "m": float("nan")}]


def test_ablation_stats_are_mean_and_std_over_the_finite_ok_samples():
    st = {s["controller"]: s for s in figures.ablation_stats(TABLE, "m")}
    assert st["full"]["n"] == 3 and st["full"]["n_ok"] == 2 and st["full"]["n_value"] == 2
    assert st["full"]["mean"] == pytest.approx(2.0) and st["full"]["std"] == pytest.approx(1.0)
    assert st["none"]["mean"] == pytest.approx(2.0) and st["none"]["n_value"] == 1


def test_ablation_chart_is_drawn_or_declined(tmp_path):
    p = figures.ablation_chart("x-ablation", TABLE, ["m", "absent"], tmp_path / "a.png")
    assert p is not None and p.stat().st_size > 5000
    assert figures.ablation_chart("x-ablation", TABLE, ["absent"], tmp_path / "b.png") is None


def _run(folder, t, y, ref):
    folder.mkdir()
    np.savez_compressed(folder / "timeseries.npz", **{
        "plant/t": t, "plant/values": np.c_[y], "plant/labels": np.array(["y [m]"]),
        "reference/t": t, "reference/values": np.c_[ref], "reference/labels": np.array(["y_d [m]"])})
    return folder


def test_overlay_reads_signals_by_label_and_names_what_is_missing(tmp_path):
    t = np.linspace(0, 1, 11)
    dirs = {"a": _run(tmp_path / "a", t, t, 0 * t), "b": _run(tmp_path / "b", t, 2 * t, 0 * t),
            "c": None}
    spec = Overlay(title="y", runs=["a", "b", "c"], y=Signal(logger="plant", signal="y", minus="y_d",
                                                                minus_logger="reference"))
    path, note = figures.overlay(spec, dirs, tmp_path / "o.png")
    assert path is not None and path.stat().st_size > 5000
    assert "c (not made in this build)" in note
    assert figures._signal(figures._load(dirs["b"]), spec.y)[1][-1] == pytest.approx(2.0)
    spec.y = Signal(logger="plant", signal="nothing")
    path, note = figures.overlay(spec, dirs, tmp_path / "p.png")
    assert path is None and "no signal plant/nothing" in note


def test_paired_panels_share_their_y_axis_and_events_come_back(tmp_path):
    """Two runs of one declared Plot, one figure: each row on one y scale (the larger
    run's range), and the events stored in timeseries.npz drawn in both columns."""
    from neuroadapt.diagrams.loop import Event
    from neuroadapt.scenarios.artifacts import write_timeseries
    from neuroadapt.scenarios.family import RunData
    from neuroadapt.scenarios.plotting import Curve, Panel, Plot, shared_figure

    t = np.linspace(0, 10, 101)
    runs = []
    for k, amp in enumerate((1.0, 5.0)):
        d = RunData(f"r{k}", {"plant": t}, {"plant": np.c_[amp * np.sin(t)]}, {"plant": ["y [m]"]}, 10.0,
                    events=[Event(3.0, "left elevator hardover"), Event(6.0, "left aileron hardover")])
        (tmp_path / d.scenario).mkdir()
        write_timeseries(d, tmp_path / d.scenario / "timeseries.npz")
        runs.append(figures.run_data(tmp_path / d.scenario, d.scenario))
    assert [(e.time_s, e.label) for e in runs[0].events] == [(3.0, "left elevator hardover"),
                                                             (6.0, "left aileron hardover")]
    plot = Plot("p.png", "p", [Panel("y [m]", [Curve("plant", "y", "y")])])
    fig, axes = shared_figure(runs, plot)
    lo0, hi0 = axes[0][0].get_ylim()
    assert (lo0, hi0) == axes[0][1].get_ylim() and hi0 >= 5.0
    # each failure in its own colour
    lines = [ln for ln in axes[0][0].get_lines() if ln.get_xdata()[0] in (3.0, 6.0)]
    assert len({ln.get_color() for ln in lines}) == 2
