"""report.md (one table per metric group, legend, paper values, embedded analysis) and the
output-folder check (a folder holding another scenario's artifacts gives a warning)."""
import json
import re
import warnings

import pytest

from neuroadapt.scenarios import artifacts, loading


def _tables(md: str) -> list[list[str]]:
    """Every Markdown table of ``md`` as its list of lines."""
    out, cur = [], []
    for line in md.splitlines() + [""]:
        if line.startswith("|"):
            cur.append(line)
        elif cur:
            out.append(cur)
            cur = []
    return out


def _cells(row: str) -> list[str]:
    return [c.strip() for c in re.split(r"(?<!\\)\|", row)[1:-1]]


def _report(tmp_path, name: str, metrics: dict, analysis=None) -> str:
    sc = loading.load_scenario(name)
    base = {"scenario": sc.name, "status": "ok", "reason": None, "overrides": [],
            "sim_time_s": 1.0, "wall_time_s": 0.5, "real_time_factor": 2.0, "seed": 0}
    artifacts.write_report(sc, {**base, **metrics}, tmp_path, [], analysis)
    return (tmp_path / "report.md").read_text()


LANDING = {
    "touchdown": {"occurred": True, "x_m": 210.0, "sink_rate_mps": 0.4},
    "pill_box": {
        "x": {"value": 210.0, "limits": [100.0, 300.0], "pass": True, "margin": 0.9},
        "V_T": {"value": 80.0, "min": 60.0, "pass": True, "margin": 1.05},
        "pass": True, "worst": "x"},
    "surfaces_deg": {"max_abs": {"el_l": 8.0, "el_r": 20.0},
                     "saturated_s": {"el_l": 0.0, "el_r": 1.5}},
    "tracking": {"rms_cross_track_m": {"1": 0.1, "2": 3.0},
                 "rms_altitude_error_m": {"1": 1.0, "2": 2.0},
                 "max_abs_cross_track_m": 4.0},
    "failures": [{"surface": "el_l", "time_s": 10.0}, {"surface": "ail_l", "time_s": 8.0}],
}


def test_each_nested_group_has_its_own_table(tmp_path):
    md = _report(tmp_path, "landing-ssrc-el-ail", LANDING)
    for group in ("touchdown", "pill_box", "surfaces_deg", "tracking", "failures"):
        assert f"### `{group}`" in md
    tables = _tables(md)
    # no cell holds a flattened dict ("x: value: ...") as the old report did
    assert not any("value:" in line for t in tables for line in t)
    pill = next(t for t in tables if any(line.startswith("| `x` | 210") for line in t))
    header = _cells(pill[0])
    assert header[:4] == ["", "value", "pass", "margin"] and "paper" in header
    row = dict(zip(header, _cells(pill[2])))
    assert row["other fields"] == "limits [100, 300]" and row["unit"] == "m"
    assert "Table 1" in row["paper"]
    # the tracking group: a segment-by-column matrix and its scalar below it
    seg = next(t for t in tables if _cells(t[0])[:3] == ["", "1", "2"])
    assert _cells(seg[2])[:3] == ["`rms_cross_track_m`", "0.1", "3"]
    assert any("`max_abs_cross_track_m`" in line for t in tables for line in t)
    # every table row has as many cells as its header
    for t in tables:
        assert all(len(_cells(r)) == len(_cells(t[0])) for r in t), t


def test_the_legend_explains_margins_and_the_paper_column(tmp_path):
    md = _report(tmp_path, "landing-ssrc-el-ail", LANDING)
    legend = md.split("## Legend", 1)[1].split("## Metrics", 1)[0]
    assert "margin" in legend and "above 1" in legend and "79 m/s" in legend
    sp = _report(tmp_path, "short-period", {"alpha_nrmse_pre_failure": 0.2})
    assert "NRMSE = rms(alpha - alpha_d) / rms(alpha_d)" in sp
    row = next(line for line in sp.splitlines() if line.startswith("| `alpha_nrmse_pre"))
    assert _cells(row)[-1].startswith("alpha tracking error")


def test_paper_values_only_for_the_papers_own_case(tmp_path):
    m = {"disturbance_cancel_time_s": 0.8}
    rbf = _report(tmp_path, "manipulator-rbf", m)
    assert "cancelled after 1 s" in rbf
    nominal = _report(tmp_path, "manipulator-nominal", m)
    assert "cancelled after 1 s" not in nominal


def test_analysis_block_cannot_break_the_report(tmp_path):
    analysis = ("# Trim table\n\nA (rows: roll, pitch):\n\n      -3.8   70.9\n      70.9    3.8\n\n"
                "line one\nline two\n- a list item\n\n## Sub\n")
    md = _report(tmp_path, "short-period", {}, analysis)
    assert [line for line in md.splitlines() if line.startswith("# ")] == ["# short-period"]
    assert "### Trim table" in md and "#### Sub" in md
    block = md.split("A (rows: roll, pitch):", 1)[1]
    assert block.lstrip().startswith("```\n      -3.8   70.9\n      70.9    3.8\n```")
    assert "line one\\\nline two\n" in md          # kept on two lines (hard break)


def test_embed_keeps_code_fences_and_tables():
    text = "| a | b |\n|---|---|\n| 1 | 2 |\n\n```\n# not a heading\n```\n"
    out = artifacts.embed_markdown(text)
    assert out[:3] == ["| a | b |", "|---|---|", "| 1 | 2 |"]
    assert "# not a heading" in out


def _foreign(tmp_path, name):
    (tmp_path / "metrics.json").write_text(json.dumps({"scenario": name}))


def test_out_dir_with_another_scenarios_artifacts_warns(tmp_path):
    _foreign(tmp_path, "crane")
    with pytest.warns(UserWarning, match=r"holds the artifacts of scenario 'crane'"):
        artifacts.prepare_out_dir(tmp_path, "short-period")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        artifacts.prepare_out_dir(tmp_path, "crane")          # the same scenario again
        artifacts.prepare_out_dir(tmp_path / "new", "crane")  # an empty folder
        artifacts.prepare_out_dir(tmp_path)                   # no name: no check


def test_owner_from_report_or_diagram(tmp_path):
    (tmp_path / "report.md").write_text("# rbv\n\ntext\n")
    assert artifacts.artifacts_owner(tmp_path) == "rbv"
    d = tmp_path / "d"
    d.mkdir()
    (d / "diagram.dot").write_text('digraph "landing-calm" {\n}\n')
    assert artifacts.artifacts_owner(d) == "landing-calm"
    assert artifacts.artifacts_owner(tmp_path / "none") is None


def test_cell_escapes_pipes_and_writes_json_booleans():
    assert artifacts._cell("a|b") == "a\\|b"
    assert artifacts._cell(True) == "true" and artifacts._cell(None) == "null"
    assert artifacts._cell([1.23456, 2]) == "[1.235, 2]"
