"""The gallery's unit of work: one scenario run with every artifact, on any engine.

``run_with_artifacts(sample)`` is what the campaign engine (``execute.execute``) calls
in a worker: the sample dict has the engine's ``index`` and ``key`` and the gallery's
``scenario``, ``overrides`` and ``out`` (the run's folder).  Like
``execute.run_sample`` it never raises; its record carries the whole metrics.json.
"""
import time
import traceback
import warnings
from pathlib import Path


def run_with_artifacts(sample: dict) -> dict:
    t0, c0 = time.perf_counter(), time.process_time()
    rec = {"index": sample["index"], "key": sample["key"], "scenario": sample["scenario"],
           "status": "error", "reason": None, "metrics": {}, "files": [], "warnings": [],
           "wall_time_s": None, "sample_time_s": None, "cpu_time_s": None}
    try:
        from neuroadapt.scenarios import runner

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = runner.run(sample["scenario"], sample["overrides"], sample["out"])
        m = result.metrics
        rec["status"], rec["reason"] = m.get("status"), m.get("reason")
        rec["wall_time_s"] = m.get("wall_time_s")
        rec["metrics"] = m
        rec["files"] = sorted(Path(f).name for f in result.files)
        rec["warnings"] = [str(w.message) for w in caught]
    except KeyboardInterrupt:
        rec["status"], rec["reason"] = "interrupted", "interrupted by the user"
    except Exception as exc:               # one bad run never stops the gallery
        last = traceback.extract_tb(exc.__traceback__)[-1:]
        where = f" at {Path(last[0].filename).name}:{last[0].lineno}" if last else ""
        rec["reason"] = f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}{where}"
    rec["sample_time_s"] = round(time.perf_counter() - t0, 4)
    rec["cpu_time_s"] = round(time.process_time() - c0, 4)
    return rec
