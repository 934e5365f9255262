"""The quick gallery, built into a temporary folder and opened in headless Chromium.

Builds ``neuroadapt gallery --quick`` (2 workers) once, loads ``index.html`` from file://
in Debian's ``chromium`` over the DevTools protocol (tests/campaigns/gallery/chromium.py)
and checks: no console errors, exceptions or failed loads; every image loaded
(naturalWidth > 0); a section and a claims table for every paper; no external URL in the
page and no request other than file: / data:.  The screenshot is saved beside the page
(``gallery-screenshot.png``) and, when NEUROADAPT_SCREENSHOT_DIR is set, copied there.
Skipped, with the reason, when chromium is not installed.
"""
import json
import os
import shutil
from pathlib import Path

import pytest

from neuroadapt.campaigns.gallery.build import build
from neuroadapt.campaigns.gallery.claims import load_all
from tests.campaigns.gallery import chromium

PAPERS = [p.paper for p in load_all()]


@pytest.fixture(scope="module")
def quick_gallery(tmp_path_factory):
    out = tmp_path_factory.mktemp("gallery")
    index = build(out, workers=2, quick=True)
    return index


def test_quick_gallery_files(quick_gallery):
    out = quick_gallery.parent
    data = json.loads((out / "gallery.json").read_text())
    assert [p["paper"] for p in data["papers"]] == PAPERS
    assert data["quick"] is True
    # every claim has a verdict, and a made claim names the run its number came from
    for p in data["papers"]:
        for c in p["claims"]:
            assert c["verdict"] in ("reproduced", "partly", "not reproduced", "not run")
            assert c["ours"]["ref"]
    size = (out / "index.html").stat().st_size + sum(f.stat().st_size for f in (out / "assets").rglob("*")
                                                     if f.is_file())
    assert size == data["page_bytes"] and size < 30e6
    text = (out / "index.html").read_text()
    assert "neuroadapt gallery --out" in text and "--quick" in text     # the command to remake it
    assert data["commit"] in text


def test_quick_gallery_in_chromium(quick_gallery):
    if chromium.find_chromium() is None:
        pytest.skip("chromium is not installed (Debian: apt-get install chromium); "
                    "the gallery's browser check needs it")
    shot = quick_gallery.parent / "gallery-screenshot.png"
    seen = chromium.load_page(quick_gallery.resolve().as_uri(), shot)
    if os.environ.get("NEUROADAPT_SCREENSHOT_DIR"):
        shutil.copy(shot, Path(os.environ["NEUROADAPT_SCREENSHOT_DIR"]) / shot.name)
    check = seen["check"]
    assert seen["errors"] == [], seen["errors"]
    bad = [u for u in seen["requests"] if not u.startswith(("file:", "data:", "about:"))]
    assert bad == [], bad
    assert check["external"] == []
    assert check["sections"] == [f"paper-{p}" for p in PAPERS]
    tables = {t["in_section"]: t for t in check["claims_tables"]}
    for p in PAPERS:
        assert tables[f"paper-{p}"]["rows"] > 0
    assert check["images"], "no image on the page"
    not_loaded = [i["src"] for i in check["images"] if not (i["complete"] and i["w"] > 0)]
    assert not_loaded == []
    assert all(f"#paper-{p}" in check["nav"] for p in PAPERS)
    assert shot.stat().st_size > 10000
