"""The README's first screen (issue 22): one sentence, one picture, two commands, the five
designs with a status line of at most 15 words each, and a link to the gallery docs."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def test_readme_first_screen():
    text = (ROOT / "README.md").read_text()
    first = text.split("\n## ", 1)[0]
    pics = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", first)
    assert len(pics) == 1 and (ROOT / pics[0]).is_file(), pics
    block = re.findall(r"```sh\n(.*?)```", first, re.S)
    assert len(block) == 1 and len([ln for ln in block[0].splitlines() if ln.strip()]) == 2
    rows = [r for r in first.splitlines() if re.match(r"^\| 00\d \|", r)]
    assert [r.split("|")[1].strip() for r in rows] == ["000", "001", "002", "003", "004"]
    for r in rows:
        status = r.strip("|").split("|")[-1]
        assert len(status.split()) <= 15, status
    assert "docs/gallery.md" in first
    assert "Times, measured" not in text          # the timing logs live in docs/benchmarks.md
