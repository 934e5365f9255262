"""Micro-benchmark of the F-16 derivatives and a 60 s open-loop Simulator run.

Run:  .venv/bin/python benchmarks/bench_f16.py [--against REV] [--no-sim]
Prints a table: microseconds per call of the model (``derivatives``, numpy in / numpy
out; the list-based ``evaluate``; the compiled ``evaluate_array`` and a 7-point stack,
where the tree has them), and wall time / real-time factor of a 60 s open-loop run
from the level approach trim (83 m/s, 600 m) with a +-1 deg elevator doublet, for a
few integrators and logger periods (each logger sample ends an integrator step).

``--against REV`` also times the model of revision REV side by side (fresh
subprocesses, old and new alternately, best of three, CPU time), checked out with
``git worktree`` as ``compare_commits.py`` does; and the start-up of the compiled
model: the first call on a cold numba cache (compile) and on a warm one.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np


from pydrake.systems.analysis import Simulator  # noqa: E402
from pydrake.systems.framework import DiagramBuilder  # noqa: E402
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput  # noqa: E402

from neuroadapt.plants.f16 import model as m  # noqa: E402
from neuroadapt.plants.f16 import trim as tr  # noqa: E402
from neuroadapt.plants.f16.plant import F16Plant  # noqa: E402


_PER_CALL = r'''
import json, sys, time
import numpy as np
from neuroadapt.plants.f16 import model as m
n = int(sys.argv[1])
p = m.F16Params()
x = np.array([83.0, 0.197, 0.0, 0.0, 0.197, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 600.0, 12700.0])
u = np.array([0.16, -0.024, -0.024, 0.0, 0.0, 0.0])
w = np.array([2.0, -1.0, 0.5])
xl, ul, wl = x.tolist(), u.tolist(), w.tolist()
cases = {"derivatives (numpy, wind)": lambda: m.derivatives(x, u, w, p),
         "derivatives (numpy, no wind)": lambda: m.derivatives(x, u, np.zeros(3), p),
         "evaluate (lists, wind)": lambda: m.evaluate(xl, ul, wl, p)}
if hasattr(m, "evaluate_array"):
    pv = p.vector()
    cases["evaluate_array (compiled, wind)"] = lambda: m.evaluate_array(x, u, w, pv)
    X, U, W = np.tile(x, (7, 1)), np.tile(u, (7, 1)), np.tile(w, (7, 1))
    cases["evaluate, 7-point stack, per point"] = lambda: m.evaluate(X, U, W, p)
out = {}
for name, f in cases.items():
    f()
    t = time.process_time()
    for _ in range(n):
        f()
    out[name] = (time.process_time() - t) / n * 1e6 / (7 if "7-point" in name else 1)
print(json.dumps(out))
'''

_START = r'''
import json, time
t0 = time.perf_counter()
from neuroadapt.plants.f16 import model as m
t1 = time.perf_counter()
m.evaluate([83.0, 0.2, 0, 0, 0.2, 0, 0, 0, 0, 0, 0, 600.0, 1.2e4], [0.16, 0, 0, 0, 0, 0],
           [0, 0, 0], m.F16Params())
t2 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "first_call_s": t2 - t1}))
'''


def _subprocess(code: str, args=(), env=None) -> dict:
    """``code`` run by this interpreter in a fresh process, outside the tree (so that
    PYTHONPATH picks the ``neuroadapt`` it names); its last line is JSON."""
    import json
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as cwd:
        p = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True,
                           text=True, env=env, check=True, cwd=cwd)
    return json.loads(p.stdout.strip().splitlines()[-1])


def bench_derivatives(n: int = 20000, shim: Path | None = None) -> dict:
    """Microseconds (CPU) per model call, in a fresh interpreter (of ``shim``'s tree)."""
    import os
    env = dict(os.environ)
    if shim is not None:
        env["PYTHONPATH"] = str(shim)
    return _subprocess(_PER_CALL, [n], env)



def start_up() -> dict:
    """First model call on a cold numba cache (an empty NUMBA_CACHE_DIR: compiles) and on
    the warm cache that run leaves."""
    import os
    import tempfile
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = _subprocess(_START, env=env)
        warm = _subprocess(_START, env=env)
    return {"cold": cold, "warm": warm}


def side_by_side(rev: str, n: int = 20000, repeat: int = 3) -> None:
    """The model's per-call cost at ``rev`` and in this tree (best of ``repeat``)."""
    import tempfile
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from compare_commits import ROOT, _checkout, _shim
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        old = _checkout(rev, tmp / "old")
        try:
            shims = {"old": _shim(old, tmp / "shim_old"), "new": _shim(ROOT, tmp / "shim_new")}
            best: dict = {"old": {}, "new": {}}
            for _ in range(repeat):
                for side in ("old", "new"):
                    for k, v in bench_derivatives(n, shims[side]).items():
                        best[side][k] = min(best[side].get(k, float("inf")), v)
        finally:
            import subprocess
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(old)],
                           check=False)
    print(f"F-16 model, CPU us per call (best of {repeat} x {n} calls), {rev} against this tree")
    print(f"{'case':38s} {'old':>8s} {'new':>8s} {'new/old':>8s}")
    for k in best["new"]:
        o = best["old"].get(k)
        n_ = best["new"][k]
        print(f"{k:38s} {o if o is not None else float('nan'):8.2f} {n_:8.2f} "
              f"{(n_ / o) if o else float('nan'):8.2f}")


def _doublet_source(trim, amp, t0, width):
    from pydrake.trajectories import PiecewisePolynomial
    from pydrake.systems.primitives import TrajectorySource
    u0 = trim.controls
    times = [0.0, t0, t0 + width, t0 + 2 * width, 1e6]
    vals = []
    for k in (0.0, amp, -amp, 0.0, 0.0):
        v = u0.copy()
        v[1] += k
        v[2] += k
        vals.append(v)
    traj = PiecewisePolynomial.ZeroOrderHold(times, np.array(vals).T)
    return TrajectorySource(traj)


def bench_simulation(integrator: str, accuracy: float, max_step: float,
                     log_period: float = 0.1, duration: float = 60.0) -> dict:
    from pydrake.systems.analysis import ResetIntegratorFromFlags
    p = m.F16Params(xcg=0.25)       # statically stable c.g.: the open loop stays in the tables
    r = tr.trim_level(83.0, 600.0, p)
    b = DiagramBuilder()
    plant = b.AddNamedSystem("f16", F16Plant(p, r.state))
    src = b.AddNamedSystem("doublet", _doublet_source(r, math.radians(1.0), 5.0, 1.0))
    wind = b.AddNamedSystem("wind", ConstantVectorSource(np.zeros(3)))
    b.Connect(src.get_output_port(), plant.GetInputPort("controls"))
    b.Connect(wind.get_output_port(), plant.GetInputPort("wind_ned"))
    LogVectorOutput(plant.GetOutputPort("state"), b, log_period)
    diagram = b.Build()
    sim = Simulator(diagram)
    ResetIntegratorFromFlags(sim, integrator, max_step)
    integ = sim.get_mutable_integrator()
    if accuracy > 0:
        integ.set_target_accuracy(accuracy)
    sim.Initialize()
    t0 = time.perf_counter()
    sim.AdvanceTo(duration)
    wall = time.perf_counter() - t0
    return {"wall_s": wall, "rtf": duration / wall,
            "steps": integ.get_num_steps_taken(),
            "derivative_evals": integ.get_num_derivative_evaluations()}


def main() -> None:
    import argparse
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--against", metavar="REV", help="also time the model of revision REV")
    ap.add_argument("--no-sim", action="store_true", help="skip the open-loop runs")
    a = ap.parse_args()
    if a.against:
        side_by_side(a.against)
        su = start_up()
        print(f"start-up of the compiled model: cold cache import {su['cold']['import_s']:.2f} s"
              f" + first call {su['cold']['first_call_s']:.2f} s; warm cache import "
              f"{su['warm']['import_s']:.2f} s + first call {su['warm']['first_call_s']:.2f} s")
    else:
        print("F-16 model, CPU us per call (mean over 20 000 calls)")
        print(f"{'case':38s} {'us/call':>8s}")
        for k, v in bench_derivatives().items():
            print(f"{k:38s} {v:8.2f}")
    print()
    if a.no_sim:
        return
    print("60 s open loop from level approach trim (83 m/s, 600 m, xcg 0.25), +-1 deg elevator doublet")
    print(f"{'integrator':34s} {'log s':>6s} {'wall s':>7s} {'RTF':>6s} {'steps':>6s} "
          f"{'f evals':>8s}")
    for name, acc, hmax, log in (("runge_kutta3", 1e-4, 0.1, 0.1),
                                 ("runge_kutta3", 1e-6, 0.1, 0.1),
                                 ("runge_kutta3", 1e-4, 0.1, 0.02),
                                 ("runge_kutta2", 0.0, 0.01, 0.1),
                                 ("radau3", 1e-4, 0.1, 0.1)):
        res = bench_simulation(name, acc, hmax, log)
        label = f"{name} acc={acc:g} hmax={hmax:g}"
        print(f"{label:34s} {log:6.2f} {res['wall_s']:7.3f} {res['rtf']:6.0f} "
              f"{res['steps']:6d} {res['derivative_evals']:8d}")


if __name__ == "__main__":
    main()
