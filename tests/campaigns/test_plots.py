"""campaigns/plots.py: a heat map says which cells were not run and which ran without a
value (hatch, text and a legend), and keeps the numbers of the others."""
import numpy as np
from matplotlib.patches import Rectangle

from neuroadapt.campaigns import plots
from neuroadapt.campaigns.spec import Envelope, load_campaign

GRID = """
description: grid
base: short-period
controllers:
  - {name: abnc}
vary:
  - {name: t_f, keys: ["config.failures[0].time_s"], values: [100, 250]}
  - {name: pos, keys: ["config.failures[0].position_deg"], values: [-20, 0, 20]}
seed_samples: false
"""


def _campaign(tmp_path):
    p = tmp_path / "grid.yaml"
    p.write_text(GRID)
    return load_campaign(str(p))


def _row(t_f, pos, status="ok", value=0.5):
    return {"controller": "abnc", "t_f": t_f, "pos": pos, "status": status,
            "success": status == "ok", "m": value if status == "ok" else None}


def _table():
    # (250, 20) not run (an interrupted campaign); (100, 20) ran and diverged
    return [_row(100, -20, value=0.2), _row(100, 0, value=0.4), _row(100, 20, "diverged"),
            _row(250, -20, value=0.3), _row(250, 0, value=0.6)]


def _texts(fig):
    return [t.get_text() for ax in fig.axes for t in ax.texts]


def test_not_run_cells_are_hatched_and_explained(tmp_path):
    fig = plots.envelope_figure(_campaign(tmp_path), _table(), Envelope(x="t_f", y="pos", metric="m"))
    ax = fig.axes[0]
    hatched = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_hatch()]
    assert len(hatched) == 1
    # the one cell not run: x index 1 (t_f = 250), y index 2 (pos = 20)
    assert np.allclose(hatched[0].get_xy(), (0.5, 1.5))
    texts = _texts(fig)
    assert texts.count("not run") == 1 and texts.count("x") == 1
    assert "0.2" in texts and "0.6" in texts
    legend = [t.get_text() for lg in fig.legends for t in lg.get_texts()]
    assert any(t.startswith("not run") for t in legend)
    assert any(t.startswith("x: run, but no run with status ok") for t in legend)


def test_success_map_has_no_x_and_no_legend_when_every_cell_ran(tmp_path):
    table = _table() + [_row(250, 20, "diverged")]
    fig = plots.envelope_figure(_campaign(tmp_path), table, Envelope(x="t_f", y="pos"))
    texts = _texts(fig)
    assert "not run" not in texts and "x" not in texts
    assert "0%" in texts and "100%" in texts          # the diverged cells are 0 % success
    assert not fig.legends


def test_envelope_writes_the_png(tmp_path):
    path = plots.envelope(_campaign(tmp_path), _table(), Envelope(x="t_f", y="pos", metric="m"),
                          tmp_path / "env.png")
    assert path.exists() and path.stat().st_size > 5000
