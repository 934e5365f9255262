"""Scenario family ``landing``: the F-16 landing of paper 000 (Sec. III-IV, Figs. 4-8).

Metrics (spec section 8 contract): touchdown values interpolated at the first
downward crossing of h_TD after the flare start, the Table 1 pill box per variable
with its margin and the worst variable, surface maxima, saturation times and
rates, throttle, envelope extremes, tracking errors per segment, neuron counts,
wind statistics, failures and the static trim-with-failures feasibility check.
"""

import math
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from neuroadapt.diagrams import landing as dg
from neuroadapt.plants.f16 import model as f16m
from neuroadapt.plants.f16 import trim as f16trim
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import rms
from neuroadapt.scenarios.plotting import figure, finish, save
from neuroadapt.systems.landing.allocation import SURFACES, output_names
from neuroadapt.systems.landing.guidance import LandingPath

R2D = 180.0 / math.pi
PILL_BOX = {"x": (100.0, 300.0), "y": 5.0, "V_T": 60.0, "sink_rate": 1.0, "bank": 10.0}
V_T_SCALE = 19.0          # 79 - 60 m/s: margin scale of the speed (spec section 8)
SAT_TOL_DEG = 0.1


# ---------------------------------------------------------------------------
# kinematics of logged states (vectorised)
# ---------------------------------------------------------------------------
def _velocity_ned(X: np.ndarray):
    vt, al, be, ph, th, ps = (X[:, i] for i in range(6))
    u, v, w = vt * np.cos(al) * np.cos(be), vt * np.sin(be), vt * np.sin(al) * np.cos(be)
    cph, sph, cth, sth, cps, sps = np.cos(ph), np.sin(ph), np.cos(th), np.sin(th), np.cos(ps), np.sin(ps)
    nd = u * cth * cps + v * (sph * cps * sth - cph * sps) + w * (cph * sth * cps + sph * sps)
    ed = u * cth * sps + v * (sph * sps * sth + cph * cps) + w * (cph * sth * sps - sph * cps)
    hd = u * sth - v * sph * cth - w * cph * cth
    return nd, ed, hd


def touchdown(data: RunData, config: dg.Config) -> dict:
    """Touchdown values at the first downward crossing of h_TD after the flare start
    (linear interpolation between the logged samples)."""
    t = data.times.get("state", np.zeros(0))
    if t.size < 2:
        return {"occurred": False}
    X = data.values["state"]
    flare_t = data.column("path", "flare_time")
    h_td = config.trajectory.touchdown_cg_height_m + config.plant.ground_altitude_m
    h = X[:, 11]
    idx = np.nonzero((flare_t[1:] >= 0) & (h[:-1] > h_td) & (h[1:] <= h_td))[0]
    if idx.size == 0:
        return {"occurred": False}
    i = int(idx[0])
    f = (h[i] - h_td) / (h[i] - h[i + 1])
    nd, ed, hd = _velocity_ned(X[i:i + 2])
    wa = data.values["wind_axes"][i:i + 2]

    def lerp(a):
        return float(a[0] + f * (a[1] - a[0]))

    chi_k = np.arctan2(ed, nd)
    crab = (X[i:i + 2, 5] - chi_k + np.pi) % (2 * np.pi) - np.pi
    return {"occurred": True, "t_s": lerp(t[i:i + 2]), "x_m": lerp(X[i:i + 2, 9]),
            "y_m": lerp(X[i:i + 2, 10]), "V_T_mps": lerp(wa[:, 3]),
            "V_ground_mps": lerp(X[i:i + 2, 0]), "sink_rate_mps": -lerp(hd),
            "phi_deg": lerp(X[i:i + 2, 3]) * R2D, "theta_deg": lerp(X[i:i + 2, 4]) * R2D,
            "alpha_deg": lerp(wa[:, 4]) * R2D, "beta_deg": lerp(wa[:, 5]) * R2D,
            "crab_deg": lerp(crab) * R2D}


def pill_box(td: dict) -> dict:
    """Table 1 per variable with margin (distance to the nearest limit / scale)."""
    keys = ("x", "y", "V_T", "sink_rate", "bank")
    if not td.get("occurred"):
        out = {k: {"value": None, "pass": False, "margin": None} for k in keys}
        out.update({"pass": False, "worst": None})
        return out
    x, y, v, s, b = td["x_m"], td["y_m"], td["V_T_mps"], td["sink_rate_mps"], td["phi_deg"]
    lo, hi = PILL_BOX["x"]
    out = {
        "x": {"value": x, "limits": [lo, hi], "pass": lo <= x <= hi,
              "margin": min(x - lo, hi - x) / 100.0},
        "y": {"value": y, "limit_abs": PILL_BOX["y"], "pass": abs(y) < PILL_BOX["y"],
              "margin": (PILL_BOX["y"] - abs(y)) / PILL_BOX["y"]},
        "V_T": {"value": v, "min": PILL_BOX["V_T"], "pass": v >= PILL_BOX["V_T"],
                "margin": (v - PILL_BOX["V_T"]) / V_T_SCALE},
        "sink_rate": {"value": s, "max": PILL_BOX["sink_rate"], "pass": s < PILL_BOX["sink_rate"],
                      "margin": 1.0 - s / PILL_BOX["sink_rate"]},
        "bank": {"value": b, "limit_abs_deg": PILL_BOX["bank"], "pass": abs(b) <= PILL_BOX["bank"],
                 "margin": (PILL_BOX["bank"] - abs(b)) / PILL_BOX["bank"]},
    }
    out["pass"] = all(out[k]["pass"] for k in keys)
    out["worst"] = min(keys, key=lambda k: out[k]["margin"])
    return out


# ---------------------------------------------------------------------------
# static trim with failed surfaces (pre-run feasibility, spec section 4)
# ---------------------------------------------------------------------------
@lru_cache(maxsize=32)
def _trim_with_failures(failures: tuple, allocation: str, k: float, xcg: float,
                        V: float, h: float) -> dict:
    """Straight level flight at (V, h) with the failed surfaces fixed; the free
    surfaces are those the allocation can still move (SSRC: the healthy member of
    each pair follows the pair's command; MSRC: every healthy surface), phi = 0 unless
    fewer than three surface freedoms remain (then phi is solved for)."""
    params = f16m.F16Params(xcg=xcg, diff_elevator_roll_fraction=k)
    fixed = dict(failures)                     # actuator index -> rad
    tr = f16trim.trim_level(V, h, params)
    # surface freedoms: lists of (actuator index, sign) moved together
    if allocation == "ssrc":
        groups = [[(0, 1.0), (1, 1.0)], [(2, -1.0), (3, 1.0)], [(4, 1.0)]]
    else:
        groups = [[(i, 1.0)] for i in range(5)]
    groups = [[(i, s) for i, s in g if i not in fixed] for g in groups]
    groups = [g for g in groups if g]
    solve_phi = len(groups) < 3
    n_free = len(groups)

    def assemble(z):
        thr, al, be = z[0], z[1], z[2]
        surf = np.zeros(5)
        for i, v in fixed.items():
            surf[i] = v
        for j, g in enumerate(groups):
            for i, s in g:
                surf[i] = s * z[3 + j]
        phi = z[3 + n_free] if solve_phi else 0.0
        x = np.array(tr.state, float)
        x[1], x[2], x[3] = al, be, phi
        # level flight: theta from the rate-of-climb constraint with gamma = 0
        a = math.cos(al) * math.cos(be)
        b = math.sin(phi) * math.sin(be) + math.cos(phi) * math.sin(al) * math.cos(be)
        x[4] = math.atan2(b, a)
        x[6:9] = 0.0
        u = np.concatenate([[thr], surf])
        x[12] = f16m.thrust_command(thr, h, f16m._adc(h, V)[1])
        return x, u

    def res(z):
        x, u = assemble(z)
        xd = f16m.derivatives(x, u, [0, 0, 0], params)
        r = [xd[0], 10 * xd[1], 10 * xd[2], 10 * xd[6], 10 * xd[7], 10 * xd[8]]
        if solve_phi:
            r.append(10 * xd[5])            # no turn
        if allocation == "msrc" and n_free > 3:
            r.extend(1e-3 * np.asarray(z[3:3 + n_free]))   # minimum-norm regularisation
        return r

    z0 = [tr.controls[0], tr.state[1], 0.0] + [0.0] * n_free + ([0.0] if solve_phi else [])
    sol = least_squares(res, z0, xtol=1e-12, ftol=1e-12, max_nfev=2000)
    x, u = assemble(sol.x)
    xd = f16m.derivatives(x, u, [0, 0, 0], params)
    resid = float(np.max(np.abs([xd[0], xd[1], xd[2], xd[6], xd[7], xd[8]])))
    free = {SURFACES[i]: float(u[1 + i] * R2D) for g in groups for i, _ in g}
    within = all(abs(v) <= 25.0 for v in free.values()) and 0.0 <= u[0] <= 1.0
    return {"feasible": bool(resid < 1e-4 and within), "free_surfaces_deg": free,
            "beta_deg": float(x[2] * R2D), "phi_deg": float(x[3] * R2D),
            "throttle": float(u[0]), "residual": resid}


def trim_feasibility(config: dg.Config) -> dict:
    fails = tuple(sorted((f.surface, math.radians(f.position_deg)) for f in config.failures
                         if f.mode == "hardover"))
    if not fails:
        return {"feasible": True, "free_surfaces_deg": {}, "beta_deg": 0.0, "phi_deg": 0.0}
    return dict(_trim_with_failures(fails, config.allocation,
                                    config.plant.diff_elevator_roll_fraction, config.plant.xcg,
                                    config.trajectory.speed_mps, config.trajectory.altitude_m))


# ---------------------------------------------------------------------------
def metrics(data: RunData, config: dg.Config) -> dict:
    out = {}
    td = touchdown(data, config)
    out["touchdown"] = td
    out["pill_box"] = pill_box(td)
    t = data.times.get("state", np.zeros(0))
    if t.size == 0:
        return out
    X = data.values["state"]
    C = data.values["controls"]
    surf = C[:, 1:6] * R2D
    lim = config.actuator.position_max_deg
    dt = np.diff(t).mean() if t.size > 1 else config.log_period_s
    rate = np.abs(np.diff(surf, axis=0)) / dt if t.size > 1 else np.zeros((1, 5))
    out["surfaces_deg"] = {
        "max_abs": {s: float(np.max(np.abs(surf[:, i]))) for i, s in enumerate(SURFACES)},
        "saturated_s": {s: float(np.sum(np.abs(surf[:, i]) >= lim - SAT_TOL_DEG) * dt)
                        for i, s in enumerate(SURFACES)},
        "max_rate_deg_s": {s: float(np.max(rate[:, i])) for i, s in enumerate(SURFACES)},
    }
    thr = C[:, 0]
    lo, hi = config.throttle_limits
    out["throttle"] = {"min": float(thr.min()), "max": float(thr.max()),
                       "saturated_s": float(np.sum((thr <= lo + 1e-6) | (thr >= hi - 1e-6)) * dt)}
    wa = data.values["wind_axes"]
    out["envelope"] = {"alpha_max_deg": float(wa[:, 4].max() * R2D),
                       "beta_max_abs_deg": float(np.abs(wa[:, 5]).max() * R2D),
                       "phi_max_abs_deg": float(np.abs(X[:, 3]).max() * R2D),
                       "V_min_mps": float(wa[:, 3].min()),
                       "nz_max": float(data.column("flight_data", "nz").max())}
    seg = data.column("path", "segment").round().astype(int)
    y = data.column("path", "cross_track")
    herr = X[:, 11] - data.column("path", "h_ref")
    verr = wa[:, 3] - data.column("path", "V_ref")
    if td.get("occurred"):
        before = t <= td["t_s"]
    else:
        before = np.ones_like(t, bool)
    segs = {}
    for name, e in (("rms_cross_track_m", y), ("rms_altitude_error_m", herr),
                    ("rms_speed_error_mps", verr)):
        segs[name] = {str(k): (rms(e[(seg == k) & before]) if np.any((seg == k) & before) else None)
                      for k in range(1, 7)}
    out["tracking"] = dict(segs)
    out["tracking"]["max_abs_cross_track_m"] = float(np.abs(y[before]).max())
    out["tracking"]["rms_beta_deg"] = rms(wa[before, 5] * R2D)
    starts = {}
    for k in range(2, 7):
        hit = np.nonzero(seg == k)[0]
        starts[str(k)] = float(t[hit[0]]) if hit.size else None
    out["segment_start_s"] = starts
    names = {"nn3": ["NN3_mu", "NN3_alpha", "NN3_dp"], "nn2": ["NN2_p", "NN2_q", "NN2_r"],
             "nn1": [f"NN1_{n}" for n in output_names(config.allocation)]}
    neurons = {}
    for key, labels in names.items():
        last = data.values[key][-1]
        n = len(labels)
        for j, lab in enumerate(labels):
            neurons[lab] = int(round(last[6 + n + j]))
    out["neurons"] = neurons if config.controller == "abnc" else {}
    wc = data.values["wind_components"]
    st = data.values["wind_steps"][-1] if data.values["wind_steps"].size else []
    step_names = ([f"north_{a:g}" for a, _ in config.wind.north_steps_mps]
                  + [f"east_{a:g}" for a, _ in config.wind.east_steps_mps]
                  + [f"down_{a:g}" for a, _ in config.wind.down_steps_mps])
    out["wind"] = {"seed": data.extras.get("seed"),
                   "u_turbulence_rms_mps": rms(wc[:, 0]),
                   "step_times_s": {n: (float(v) if v >= 0 else None)
                                    for n, v in zip(step_names, st)}}
    out["failures"] = [{"surface": SURFACES[f.surface], "time_s": f.time_s, "mode": f.mode,
                        "position_deg": f.position_deg} for f in config.failures]
    out["trim_feasibility"] = trim_feasibility(config)
    return out


# ---------------------------------------------------------------------------
def plots(data: RunData, config: dg.Config, out_dir: Path) -> list:
    out_dir = Path(out_dir)
    files = []
    if data.values.get("state") is None or data.values["state"].size == 0:
        return files
    t = data.times["state"]
    X = data.values["state"]
    P = LandingPath(config.trajectory)
    td = touchdown(data, config)
    # ---- Fig. 4: ground track and altitude profile with the path
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 8))
    fig.suptitle(f"{data.scenario}: ground track and altitude profile (cf. paper Fig. 4)",
                 fontsize=10)
    th = np.linspace(P.theta_start, P.theta_start + P.sweep, 100)
    arc_n = P.centre[0] + P.R * np.cos(th)
    arc_e = P.centre[1] + P.R * np.sin(th)
    a1.plot([P.start[1], P.arc_start[1]], [P.start[0], P.arc_start[0]], "k--", lw=1,
            label="path")
    a1.plot(arc_e, arc_n, "k--", lw=1)
    a1.plot([0, 0], [P.x_3, 300.0], "k--", lw=1)
    a1.plot(X[:, 10], X[:, 9], lw=1.2, label="aircraft")
    a1.plot([-5, 5, 5, -5, -5], [100, 100, 300, 300, 100], "g-", lw=1, label="pill box")
    if td.get("occurred"):
        a1.plot(td["y_m"], td["x_m"], "rx", label="touchdown")
    a1.set_xlabel("east y [m]")
    a1.set_ylabel("north x (runway) [m]")
    a1.set_aspect("auto")
    a1.grid(True, alpha=0.3)
    a1.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    xs = np.linspace(P.x_3, P.x_flare, 400)
    a2.plot(xs, [P.h_ref(x)[0] for x in xs], "k--", lw=1, label="path h_ref (seg. 3-5)")
    fin = X[:, 9] > P.x_3 - 200
    a2.plot(X[fin, 9], X[fin, 11], lw=1.2, label="aircraft h")
    seg = data.column("path", "segment")
    fl = seg >= 6
    if fl.any():
        a2.plot(X[fl, 9], data.column("path", "h_ref")[fl], "m--", lw=1, label="flare h_d")
    if td.get("occurred"):
        a2.plot(td["x_m"], config.trajectory.touchdown_cg_height_m, "rx", label="touchdown")
    a2.axvspan(100, 300, color="g", alpha=0.15, label="pill box x")
    a2.set_xlabel("north x (runway) [m]")
    a2.set_ylabel("altitude h [m]")
    a2.grid(True, alpha=0.3)
    a2.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    files.append(save(fig, out_dir / "fig4_ground_track_profile.png"))
    # inset: the last 1500 m
    fig, (b1, b2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    fig.suptitle(f"{data.scenario}: final approach and flare (last 1.5 km)", fontsize=10)
    m = X[:, 9] > -1500
    b1.plot(X[m, 9], X[m, 10], lw=1.2, label="cross-track y")
    b1.axhspan(-5, 5, color="g", alpha=0.15, label="|y| < 5 m")
    b1.set_ylabel("east y [m]")
    b2.plot(X[m, 9], X[m, 11], lw=1.2, label="h")
    b2.plot(X[m, 9], data.column("path", "h_ref")[m], "k--", lw=1, label="h_ref / flare h_d")
    b2.axvspan(100, 300, color="g", alpha=0.15, label="pill box x")
    b2.set_ylim(0, 90)
    b2.set_ylabel("altitude h [m]")
    b2.set_xlabel("north x (runway) [m]")
    for ax in (b1, b2):
        if td.get("occurred"):
            ax.axvline(td["x_m"], color="r", ls=":", lw=1, label=f"touchdown x = {td['x_m']:.0f} m")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    files.append(save(fig, out_dir / "fig4b_final_approach.png"))
    # ---- Fig. 5: winds against altitude and time
    W = data.values["wind"]
    ug = data.column("wind_components", "u_g")
    fig, axes = plt.subplots(2, 1, figsize=(9, 7))
    fig.suptitle(f"{data.scenario}: winds (cf. paper Fig. 5)", fontsize=10)
    for ax, xv, xl in ((axes[0], X[:, 11], "altitude h [m]"), (axes[1], t, "time [s]")):
        ax.plot(xv, ug, lw=0.8, label="u_g Dryden (body x)")
        ax.plot(xv, W[:, 1], lw=1.2, label="east wind (v_w step + u_g share)")
        ax.plot(xv, W[:, 2], lw=1.2, label="down wind (w_w step + u_g share)")
        ax.set_xlabel(xl)
        ax.set_ylabel("wind [m/s]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    axes[0].invert_xaxis()
    files.append(save(fig, out_dir / "fig5_winds.png"))
    # ---- Fig. 6a-like: states
    wa = data.values["wind_axes"]
    fig, axes = figure(4, f"{data.scenario}: states (cf. paper Figs. 6a-8a)")
    axes[0].plot(t, X[:, 11], lw=1, label="h")
    axes[0].plot(t, data.column("path", "h_ref"), "k--", lw=0.8, label="h_ref")
    axes[0].set_ylabel("altitude [m]")
    axes[1].plot(t, wa[:, 3], lw=1, label="V_a (airspeed)")
    axes[1].plot(t, data.column("path", "V_ref"), "k--", lw=0.8, label="V_d")
    axes[1].set_ylabel("speed [m/s]")
    axes[2].plot(t, wa[:, 5] * R2D, lw=1, label="beta_a")
    axes[2].set_ylabel("sideslip [deg]")
    axes[3].plot(t, data.column("path", "cross_track"), lw=1, label="y (cross-track)")
    axes[3].set_ylabel("cross-track [m]")
    axes[3].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "fig6a_states.png"))
    # ---- Fig. 6b-like: surfaces and throttle
    C = data.values["controls"]
    fig, axes = figure(6, f"{data.scenario}: surfaces and throttle (cf. paper Figs. 6b-8b)",
                       row_height=1.6)
    for i, s in enumerate(SURFACES):
        axes[i].plot(t, C[:, 1 + i] * R2D, lw=1, label=s)
        axes[i].axhline(config.actuator.position_max_deg, color="0.5", lw=0.6, ls="--")
        axes[i].axhline(config.actuator.position_min_deg, color="0.5", lw=0.6, ls="--")
        axes[i].set_ylabel(f"{s} [deg]")
    axes[5].plot(t, C[:, 0], lw=1, label="throttle")
    axes[5].set_ylabel("throttle [-]")
    axes[5].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "fig6b_surfaces_throttle.png"))
    # ---- neuron counts (ABNC only)
    if config.controller != "abnc":
        return files
    fig, axes = figure(1, f"{data.scenario}: neurons per MISO network")
    for key in ("nn3", "nn2", "nn1"):
        labels = data.signals[key]
        for j, lab in enumerate(labels):
            if lab.startswith("neurons_"):
                axes[0].plot(data.times[key], data.values[key][:, j], lw=1,
                             label=f"{key.upper()} {lab[8:].split(' [')[0]}")
    axes[0].set_ylabel("neurons [-]")
    axes[0].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "neurons.png"))
    return files


def after_run(closed_loop, root_context, data: RunData, config) -> None:
    data.extras["seed"] = int(closed_loop.systems["wind"].seed)


def analysis(config: dg.Config) -> str:
    tf = trim_feasibility(config)
    lines = ["# Static trim with the failed surfaces fixed (83 m/s, 600 m, level)", ""]
    if not config.failures:
        lines.append("no failures")
    else:
        lines.append(f"allocation {config.allocation}, k = {config.plant.diff_elevator_roll_fraction}")
        lines.append(f"feasible: {tf['feasible']} (residual {tf.get('residual', 0):.2e})")
        for s, v in tf["free_surfaces_deg"].items():
            lines.append(f"- {s}: {v:+.2f} deg")
        lines.append(f"- beta {tf['beta_deg']:+.2f} deg, phi {tf['phi_deg']:+.2f} deg, "
                     f"throttle {tf.get('throttle', float('nan')):.3f}")
    return "\n".join(lines) + "\n"


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                description="F-16 landing, full ABNC cascade, SSRC/MSRC (paper 000, Sec. III-IV)",
                analysis=analysis, after_run=after_run)
