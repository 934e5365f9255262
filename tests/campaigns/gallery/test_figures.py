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
