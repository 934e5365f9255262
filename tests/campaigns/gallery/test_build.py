"""campaigns/gallery/build.py: a one-paper gallery through the campaign engine, resumed,
and on a Dask LocalCluster; the page's numbers are the run's."""
import json

import pytest

from neuroadapt.campaigns.gallery.build import build

CLAIMS = """
paper: "900"
title: "test paper"
families: []
runs:
  - {name: helicopter-no-rbf}
  - {name: helicopter-backstepping, quick: false}
claims:
  - where: "Fig. 1"
    claim: "inside the envelope"
    quote: "the tracking errors are bounded in the appointed region"
    reading: "inside at every sample"
    ours: "helicopter-no-rbf:inside_envelope"
    baseline: "helicopter-backstepping:inside_envelope"
    values: {m: "helicopter-no-rbf:envelope_margin_min_rad"}
    rule: {reproduced: "ours == true and m > baseline_margin"}
    why: {reproduced: "margin {m}"}
figures:
  - !Overlay {title: theta, runs: [helicopter-no-rbf], y: {logger: state, signal: theta}}
diagrams: [helicopter-no-rbf]
"""


@pytest.fixture
def claims_dir(tmp_path):
    d = tmp_path / "claims"
    d.mkdir()
    (d / "900.yaml").write_text(CLAIMS.replace(" and m > baseline_margin", ""))
    return d


def test_quick_build_then_resume(tmp_path, claims_dir):
    out = tmp_path / "g"
    build(out, workers=1, quick=True, claims_dir=claims_dir)
    data = json.loads((out / "gallery.json").read_text())
    assert list(data["runs"]) == ["helicopter-no-rbf"]          # the quick form skips the other
    m = json.loads((out / "runs" / "helicopter-no-rbf" / "metrics.json").read_text())
    claim = data["papers"][0]["claims"][0]
    assert claim["ours"]["value"] == m["inside_envelope"]
    assert claim["values"]["m"]["value"] == m["envelope_margin_min_rad"]
    assert claim["verdict"] == ("reproduced" if m["inside_envelope"] else "not reproduced")
    text = (out / "index.html").read_text()
    assert "helicopter-no-rbf:inside_envelope" in text and "assets/figures/900-00.png" in text
    journal = (out / "runs" / "journal.jsonl").read_text().splitlines()
    build(out, workers=1, quick=True, resume=True, claims_dir=claims_dir)
    assert (out / "runs" / "journal.jsonl").read_text().splitlines() == journal   # nothing re-run
    assert json.loads((out / "gallery.json").read_text())["papers"] == data["papers"]


def test_full_build_on_a_dask_local_cluster(tmp_path, claims_dir):
    pytest.importorskip("dask.distributed")
    out = tmp_path / "g"
    build(out, workers=2, scheduler="local", claims_dir=claims_dir)
    data = json.loads((out / "gallery.json").read_text())
    assert sorted(data["runs"]) == ["helicopter-backstepping", "helicopter-no-rbf"]
    assert all(r["status"] == "ok" for r in data["runs"].values())
    assert "dask (local)" in (out / "index.html").read_text()
