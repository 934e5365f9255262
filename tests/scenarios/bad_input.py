"""The shared helper of the bad-input catalogues (tests/scenarios/test_bad_input*.py).

Every case runs the CLI in-process (``cli.main``) and must end before simulating
with exit code 2 and one plain line on stderr, ``neuroadapt: error: ...``, that
contains the expected text (the YAML path the user wrote, the rule, the value):
no traceback, no numpy repr, no internal class name.

A family's catalogue reads::

    import pytest
    from tests.scenarios.bad_input import case_ids, run_bad

    CASES = [("crane", ["config.target.rope_m=-1"], "config.target.rope_m: must be > 0"), ...]

    @pytest.mark.parametrize("scenario,overrides,expected", CASES, ids=case_ids(CASES))
    def test_bad_override(scenario, overrides, expected, capsys, tmp_path):
        run_bad(capsys, tmp_path, scenario, overrides, expected)
"""
import re
from pathlib import Path
from typing import Sequence

from neuroadapt import cli

#: text that never belongs in a bad-input message
FORBIDDEN = ("Traceback", "np.float", "array(", "numpy", "internal error")
#: an internal parameter class named instead of the YAML path (``VirtualRateParams.K_theta``)
CLASS_PATH = re.compile(r"\b[A-Z][A-Za-z0-9]*Params\.")


def assert_one_line_error(capsys, rc: int, expected: str) -> str:
    """Exit 2 and one ``neuroadapt: error:`` line containing ``expected``; returns the line."""
    err = capsys.readouterr().err
    assert rc == 2, f"exit {rc}, expected 2; stderr:\n{err}"
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("neuroadapt: error: "), err
    assert expected in lines[0], f"{expected!r} not in {lines[0]!r}"
    for bad in FORBIDDEN:
        assert bad not in err, err
    assert not CLASS_PATH.search(lines[0]), f"an internal class is named: {lines[0]}"
    return lines[0]


def run_bad(capsys, tmp_path: Path, scenario: str, overrides: Sequence[str], expected: str,
            command: str = "run") -> str:
    """``neuroadapt <command> SCENARIO --set ...`` must fail as above, writing no artifacts."""
    out = Path(tmp_path) / "out"
    argv = [command, scenario, "--out", str(out)] + (["--quiet"] if command == "run" else [])
    for ov in overrides:
        argv += ["--set", ov]
    line = assert_one_line_error(capsys, cli.main(argv), expected)
    assert not (out / "metrics.json").exists()          # nothing was simulated
    return line


def write_yaml(folder: Path, name: str, text, encoding: str = "utf-8") -> str:
    """A scenario (or campaign) file ``folder/name`` with ``text`` (str, or bytes as is)."""
    p = Path(folder) / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode(encoding))
    return str(p)


def run_bad_file(capsys, tmp_path: Path, name: str, text, expected: str, command: str = "run") -> str:
    """A scenario file with ``text`` given to ``neuroadapt <command>`` must fail as above."""
    path = write_yaml(tmp_path, name, text)
    argv = [command, path] + (["--quiet", "--out", str(Path(tmp_path) / "o")]
                              if command == "run" else [])
    return assert_one_line_error(capsys, cli.main(argv), expected)


def case_ids(cases) -> list[str]:
    """Readable pytest ids for (scenario, overrides, expected) cases."""
    return [f"{c[0]}:{' '.join(c[1]) or 'name'}" for c in cases]
