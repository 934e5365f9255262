"""Real-time factor and headline metrics of the paper-003 helicopter scenarios, and the
controller-rate sweep (50, 45, 40 Hz) recorded in docs/helicopter.md.

Run:  .venv/bin/python benchmarks/bench_helicopter.py [--repeat N] [--sweep] [name ...]

Per scenario: the best-of-N wall time of the simulation (build excluded, no artifacts)
and RTF = simulated / wall time, then inside_envelope, the smallest envelope margin, the
rms error of the last 5 s per axis and max |v_c|. ``--sweep`` runs helicopter-ppc,
helicopter-consistent and helicopter-backstepping at 50, 45 and 40 Hz, and helicopter-ppc
with the backward-difference Omega*_dot, and with the DOB's +z_Omega term dropped.
"""
import argparse

from neuroadapt.scenarios import loading, simulation
from neuroadapt.scenarios.families import helicopter as fam

SCENARIOS = ["helicopter-ppc", "helicopter-ppc-30s", "helicopter-no-dob", "helicopter-no-rbf",
             "helicopter-backstepping", "helicopter-consistent"]


def _fmt(v, nd=4):
    if v is None:
        return "-"
    if isinstance(v, list):
        return "[" + ", ".join(f"{x:.{nd}f}" for x in v) + "]"
    return f"{v:.{nd}f}"


def run_one(name, overrides=(), repeat=1):
    best, data, sc = None, None, None
    for _ in range(repeat):
        sc = loading.load_scenario(name, list(overrides))
        data = simulation.simulate(sc)
        best = data.wall_time_s if best is None else min(best, data.wall_time_s)
    m = fam.metrics(data, sc.config)
    rtf = data.sim_time_s / best if best > 0 else float("nan")
    return data, m, rtf


HEADER = (f"{'scenario':26s} {'variant':22s} {'status':8s} {'RTF':>6s} {'inside':>6s} "
          f"{'margin':>8s}  {'rms last 5 s [rad]':26s} max|v_c|")


def row(name, variant, data, m, rtf):
    print(f"{name:26s} {variant:22s} {data.status:8s} {rtf:6.1f} {str(m['inside_envelope']):>6s} "
          f"{_fmt(m['envelope_margin_min_rad']):>8s}  {_fmt(m['tracking_error_rms_last5s_rad']):26s} "
          f"{_fmt(m['v_c_max_abs'], 3)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--sweep", action="store_true")
    ap.add_argument("names", nargs="*")
    args = ap.parse_args()
    print(HEADER)
    for name in args.names or SCENARIOS:
        row(name, "as configured", *run_one(name, repeat=args.repeat))
    if args.sweep:
        for name in ("helicopter-ppc", "helicopter-consistent", "helicopter-backstepping"):
            for hz in (50, 45, 40):
                row(name, f"{hz} Hz", *run_one(name, [f"config.period_s={1.0 / hz!r}"]))
        row("helicopter-ppc", "Omega*_dot difference",
            *run_one("helicopter-ppc", ["config.virtual_rate.rate_derivative=!BackwardDifference {}"]))
        row("helicopter-ppc", "Omega*_dot none",
            *run_one("helicopter-ppc", ["config.virtual_rate.rate_derivative=null"]))
        row("helicopter-ppc", "DOB without +z_Omega",
            *run_one("helicopter-ppc", ["config.dob.include_error_term=false"]))
        row("helicopter-ppc", "psi(0) = 1 rad",
            *run_one("helicopter-ppc", ["config.initial_attitude_rad=[0.0, 0.0, 1.0]"]))


if __name__ == "__main__":
    main()
