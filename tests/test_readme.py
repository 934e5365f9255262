"""The README's "Use it from Python" block runs as written."""
import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_python_usage_block_runs(capsys):
    text = README.read_text()
    section = text.split("## Use it from Python", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("ok 20.0")
    assert out[1].startswith("['alpha [rad]', 'q [rad/s]']")


def test_readme_links_stay_inside_the_repository():
    root = README.parent
    for doc in [README, *sorted((root / "docs").glob("*.md"))]:
        for target in re.findall(r"\]\(([^)#]+)\)", doc.read_text()):
            if re.match(r"[a-z]+://", target):
                continue
            assert (doc.parent / target).resolve().is_relative_to(root), (doc.name, target)
            assert (doc.parent / target).exists() or target.startswith("out/"), (doc.name, target)
        assert "../shared" not in doc.read_text(), doc.name
