"""Scenario family ``manipulator``: paper 002's two-link arm with a nominal-model,
adaptive-RBF or Elman controller; metrics and the paper's figure views.

Metrics (besides the runner's): ``joint_rms_error_rad`` and
``joint_max_abs_error_rad`` (per joint, over the last 5 s, error to the paper's
command q_d), ``settle_time_s`` (first time after which every joint error stays
below 0.01 rad; null if never), ``torque_max_abs_Nm``, ``torque_variation_per_s``
(total variation of each joint torque / duration: the chattering measure) and
``disturbance_compensation_rms_Nm`` (rms of (f_hat - f) - d, i.e. how far the
controller's model term is from cancelling the true model plus the disturbance,
over [1, 2] s and over the last 5 s) and ``disturbance_cancel_time_s`` (first time
after which that residual stays below 1 N m on both joints; null if never).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from neuroadapt.diagrams import manipulator as dg
from neuroadapt.plants.manipulator import ArmModel
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import (Window, WindowSpec, run_windows, settle_time,
                                          total_variation_rate, windowed)
from neuroadapt.scenarios.plotting import figure, legend_outside, save
from neuroadapt.systems.manipulator.rbf import LEAKAGE_MODES
from neuroadapt.systems.manipulator.sliding_variable import sliding_variable

SETTLE_TOL_RAD = 0.01
# the final window: the last 5 s of the scenario's duration
WINDOWS = WindowSpec(tail_s=5.0, failures=False)
FINAL = "last5s"
EARLY_WINDOW_S = (1.0, 2.0)
CANCEL_TOL_NM = 1.0        # half the constant part d1 = 2 N m


def _lam(config: dg.Config) -> np.ndarray:
    return np.asarray(config.sliding.lam, float)


def joint_errors(data: RunData) -> tuple[np.ndarray, np.ndarray]:
    """(t, e) with e = q_d - q [rad], shape (n, 2), on the state logger's samples."""
    t = data.times["state"]
    q = _columns(data, "state", ("q1", "q2"))
    q_d = _columns(data, "command", ("q1_d", "q2_d"))
    n = min(len(t), len(q_d))
    return t[:n], q_d[:n] - q[:n]


def _columns(data: RunData, logger: str, labels) -> np.ndarray:
    """The columns ``labels`` of ``logger``, shape (n, len(labels))."""
    return np.stack([data.column(logger, lab) for lab in labels], axis=1)


def model_terms(data: RunData, config: dg.Config) -> dict:
    """True-arm quantities along the logged run (MultibodyPlant evaluations).

    Returns t, f (= M qr_ddot + C qr_dot + G of the true arm, (n, 2)) and the norms
    ||M||_F, ||C||_F, ||G|| ((n, 3)).
    """
    t = data.times["state"]
    x = data.values["state"]
    ref = data.values["reference"]
    n = min(len(t), len(ref))
    arm = ArmModel(config.arm)
    lam = _lam(config)
    f = np.zeros((n, 2))
    norms = np.zeros((n, 3))
    for i in range(n):
        s = sliding_variable(x[i], ref[i], lam)
        m, c, g = arm.terms(x[i, :2], x[i, 2:])
        f[i] = m @ s[8:10] + c @ s[6:8] + g
        norms[i] = (np.linalg.norm(m), np.linalg.norm(c), np.linalg.norm(g))
    return {"t": t[:n], "f": f, "norms": norms}


def metrics(data: RunData, config: dg.Config) -> dict:
    t, e = joint_errors(data)
    ok = data.status == "ok" and t.size > 0
    out: dict = {}
    # the last 5 s of the scenario's duration (null + reason if the run stopped early)
    final = [w for w in run_windows(WINDOWS, data) if w.name == FINAL]
    values, reasons = windowed("joint_error", final, t, lambda m: m, data.sim_time_s)
    last = values[f"joint_error_{FINAL}"] if ok else None
    out["windows_s"] = {w.name: [w.t0, w.t1] for w in final}
    if reasons:
        out["null_reasons"] = reasons
    # The torque logger's sample at t holds the torque applied over (t - T, t]; its
    # sample at t = 0 precedes the first controller update (nothing applied yet).
    tt = data.times["torque"][1:]
    tau = data.values["torque"][1:]
    finite = np.all(np.isfinite(tau), axis=1) if tau.size else np.zeros(0, bool)
    out.update({
        "joint_rms_error_rad": (np.sqrt(np.mean(e[last] ** 2, axis=0)).tolist()
                                if last is not None and last.any() else None),
        "joint_max_abs_error_rad": (np.max(np.abs(e[last]), axis=0).tolist()
                                    if last is not None and last.any() else None),
        "settle_time_s": settle_time(t, e, SETTLE_TOL_RAD) if ok else None,
        "torque_max_abs_Nm": (np.max(np.abs(tau[finite]), axis=0).tolist()
                              if finite.any() else None),
        "torque_variation_per_s": (total_variation_rate(tt[finite], tau[finite])
                                   if finite.sum() > 1 else None),
    })
    comp = {"early": None, "final": None}
    out["disturbance_cancel_time_s"] = None
    if ok:
        mt = model_terms(data, config)
        n = len(mt["t"])
        fhat = _columns(data, "network", ("f_hat1", "f_hat2"))[:n]
        d = _columns(data, "disturbance", ("d1", "d2"))[:n]
        resid = (fhat - mt["f"]) - d
        wins = [Window("early", *EARLY_WINDOW_S)] + [Window("final", w.t0, w.t1) for w in final]
        values, reasons = windowed("disturbance_compensation", wins, mt["t"],
                                   lambda m: np.sqrt(np.mean(resid[m] ** 2, axis=0)).tolist(),
                                   data.sim_time_s)
        comp = {k.rsplit("_", 1)[1]: v for k, v in values.items()}
        if reasons:
            out.setdefault("null_reasons", {}).update(reasons)
        out["disturbance_cancel_time_s"] = settle_time(mt["t"], resid, CANCEL_TOL_NM)
    out["disturbance_compensation_rms_Nm"] = comp
    name = dg.controller_name(config)
    ctrl = config.controller
    leak = getattr(ctrl, "leakage", None)
    out["controller"] = name
    out["remedies"] = {
        "prefilter_rate_per_s": config.reference.prefilter_rate_per_s,
        "torque_limit_Nm": config.torque_limit_Nm or None,
        "leakage": (f"{LEAKAGE_MODES[type(leak)]} {leak.sigma}" if leak is not None and leak.sigma > 0
                    else (f"e {ctrl.e_mod}" if name == "elman" and ctrl.e_mod > 0 else None)),
        "elman_gamma": ctrl.gamma if name == "elman" else None,
    }
    return out


def plots(data: RunData, config: dg.Config, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    files = []
    cname = dg.controller_name(config)
    name = {"nominal": "nominal model", "rbf": "adaptive RBF", "elman": "Elman"}[cname]
    t = data.times["state"]
    x = data.values["state"]
    tc = data.times["command"]
    cmd = data.values["command"]
    tr = data.times["reference"]
    ref = data.values["reference"]
    prefiltered = config.reference.prefilter_rate_per_s > 0
    # Figs. 2/5 and 3/6: positions and velocities against the command
    for kind, col, unit, fname, fig_no in (("position", 0, "rad", "positions.png", "2/5"),
                                           ("velocity", 2, "rad/s", "velocities.png", "3/6")):
        fig, axes = figure(2, f"{data.scenario}: joint {kind}, {name} controller "
                              f"(cf. paper Figs. {fig_no})")
        for j, ax in enumerate(axes):
            sym = "q" if col == 0 else r"\dot q"
            ax.plot(tc, cmd[:, col + j], "k--", lw=1, label=rf"${sym}_{{{j + 1}d}}$ (paper)")
            if prefiltered:
                ax.plot(tr, ref[:, col + j], ":", color="gray", lw=1,
                        label=rf"${sym}_{{{j + 1}}}$ reference (prefiltered)")
            ax.plot(t, x[:, col + j], lw=1, label=rf"${sym}_{j + 1}$")
            ax.set_ylabel(f"joint {j + 1} {kind} [{unit}]")
            legend_outside(ax)
        axes[-1].set_xlabel("time [s]")
        files.append(save(fig, out_dir / fname))
    # tracking error, log scale, with the settling band
    te, e = joint_errors(data)
    fig, axes = figure(1, f"{data.scenario}: tracking error |q_d - q|")
    ax = axes[0]
    for j in range(2):
        ax.semilogy(te, np.maximum(np.abs(e[:, j]), 1e-7), lw=1, label=f"joint {j + 1}")
    ax.axhline(SETTLE_TOL_RAD, color="r", ls=":", lw=1, label="0.01 rad")
    ax.set_ylabel("|error| [rad]")
    ax.set_xlabel("time [s]")
    legend_outside(ax)
    files.append(save(fig, out_dir / "tracking_error.png"))
    # torques
    fig, axes = figure(2, f"{data.scenario}: joint torques")
    for j, ax in enumerate(axes):
        ax.plot(data.times["torque"][1:], data.values["torque"][1:, j], lw=0.6)
        ax.set_ylabel(f"tau{j + 1} [N m]")
    axes[-1].set_xlabel("time [s]")
    files.append(save(fig, out_dir / "torques.png"))
    if data.status != "ok" or t.size < 2:
        return files
    mt = model_terms(data, config)
    n = len(mt["t"])
    net = data.values["network"][:n]
    # Figs. 4 / 7: model approximation
    if cname in ("rbf", "nominal"):
        hat = "hat" if cname == "rbf" else "0"
        fig, axes = figure(3, f"{data.scenario}: model norms, estimate vs true arm "
                              "(cf. paper Fig. 7)")
        for k, (sym, unit) in enumerate((("M", "kg m^2"), ("C", "kg m^2/s"), ("G", "N m"))):
            ax = axes[k]
            ax.plot(mt["t"], mt["norms"][:, k], "k--", lw=1, label=rf"$\|{sym}\|$ (true)")
            lab = rf"$\|\hat{{{sym}}}\|$" if hat == "hat" else rf"$\|{sym}_0\|$ (nominal)"
            ax.plot(mt["t"], net[:, 2 + k], lw=1, label=lab)
            ax.set_ylabel(rf"$\|{sym}\|$ [{unit}]")
            legend_outside(ax)
        axes[-1].set_xlabel("time [s]")
        files.append(save(fig, out_dir / "model_norms.png"))
    else:
        fig, axes = figure(2, f"{data.scenario}: Elman estimate of f = M qr'' + C qr' + G "
                              "(+ d) (cf. paper Fig. 4)")
        d = data.values["disturbance"][:n]
        for j, ax in enumerate(axes):
            ax.plot(mt["t"], mt["f"][:, j] + d[:, j], "k--", lw=1, label=f"f{j + 1} + d{j + 1} (true)")
            ax.plot(mt["t"], net[:, j], lw=1, label=rf"$\hat f_{j + 1}$ (Elman)")
            ax.set_ylabel(f"joint {j + 1} [N m]")
            legend_outside(ax)
        axes[-1].set_xlabel("time [s]")
        files.append(save(fig, out_dir / "model_estimate.png"))
    # Figs. 8-9: disturbance and what the network term compensates beyond the true model
    d = data.values["disturbance"][:n]
    fig, axes = figure(2, f"{data.scenario}: external disturbance and its compensation "
                          "(cf. paper Figs. 8-9)")
    for j, ax in enumerate(axes):
        ax.plot(mt["t"], d[:, j], "k--", lw=1, label=f"d{j + 1}")
        ax.plot(mt["t"], net[:, j] - mt["f"][:, j], lw=1,
                label=rf"compensation $\hat f_{j + 1} - f_{j + 1}$")
        ax.set_ylabel(f"joint {j + 1} torque [N m]")
        legend_outside(ax)
    axes[-1].set_xlabel("time [s]")
    files.append(save(fig, out_dir / "disturbance_compensation.png"))
    return files


def after_run(closed_loop, context, data: RunData, config: dg.Config) -> None:
    """The Meshcat recording of the arm as ``replay.html`` (when ``config.replay``)."""
    replay = closed_loop.systems.get("replay")
    if replay is not None:
        q = data.values["command"][:, :2]           # the paper's q_d; tip by forward kinematics
        a, l1, l2 = q[:, 0], config.arm.l1, config.arm.l2
        tip = np.column_stack([l1 * np.cos(a) + l2 * np.cos(a + q[:, 1]),
                               l1 * np.sin(a) + l2 * np.sin(a + q[:, 1]), np.zeros(len(q))])
        replay.add_moving_marker("reference", "reference q_d: tip position and its path",
                                 data.times["command"], tip)
        data.files["replay.html"] = replay.html()


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                after_run=after_run,
                description="Two-link arm (MultibodyPlant): nominal-model, adaptive-RBF and "
                            "Elman controllers (paper 002)")
