"""Scenario family ``crane``: paper 004's 3-D overhead crane under adaptive HJI
sliding-mode control with two RBF networks and 15 N actuators.

Metrics (metrics.json), from the logs:

* ``final_error_m`` : |q_a(T) - target| for [x, y, l] at the last logged sample [m];
* ``settle_time_s`` : per axis, the time after which |q_a - target| < 1 cm stays (null:
  never);
* ``swing_max_deg``, ``swing_residual_deg`` : max |phi|, |theta| over the run and over
  its last 2 s [deg];
* ``u_command_max_abs_N``, ``u_applied_max_abs_N`` : max |v_i| before and |u_i| after the
  saturation [N];
* ``saturation_time_fraction`` : per axis, fraction of controller samples with
  |v_i| > u_max;
* ``u_sign_changes_per_s`` : per axis, sign changes of the applied force per second of
  run (chatter; exact zeros skipped);
* ``network_weight_norm_final``, ``network_weight_norm_max`` : ||W_hat||_F per network
  ({"saturation": .., "disturbance": ..}; networks that are off are absent);
* ``disturbance_estimate_final_N``, ``friction_final_N`` : delta2_hat and the true D at the
  end (paper Fig. 6 compares the estimate with D);
* ``targets_reached`` (every final error < 1 cm), ``force_within_limit`` (every applied
  |u_i| <= u_max + 1e-9), ``swing_below_2deg`` (the paper's claim, over the whole run).
"""
from pathlib import Path

import numpy as np

from neuroadapt.diagrams import crane as dg
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import settle_time
from neuroadapt.scenarios.plotting import figure, finish, save

AXES = ("x", "y", "l")
SETTLE_TOL_M = 0.01
RESIDUAL_WINDOW_S = 2.0
SWING_CLAIM_DEG = 2.0
NETWORKS = (("saturation", "saturation_network"), ("disturbance", "disturbance_network"))


def _floats(a):
    return [float(v) for v in a]


def _sign_changes_per_s(t, u) -> list:
    out = []
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    for j in range(u.shape[1]):
        s = np.sign(u[:, j])
        s = s[s != 0]
        n = int(np.count_nonzero(s[1:] != s[:-1])) if s.size > 1 else 0
        out.append(n / span if span > 0 else None)
    return out


def metrics(data: RunData, config: dg.Config) -> dict:
    t = data.times["crane"]
    x = data.values["crane"]
    out: dict = {}
    if t.size == 0:
        return {"final_error_m": None, "settle_time_s": None, "swing_max_deg": None,
                "swing_residual_deg": None, "u_command_max_abs_N": None,
                "u_applied_max_abs_N": None, "targets_reached": False}
    target = np.asarray(config.reference.target_m, dtype=float)
    err = x[:, :3] - target[None, :]
    out["final_error_m"] = _floats(np.abs(err[-1]))
    out["settle_time_s"] = [settle_time(t, err[:, j], SETTLE_TOL_M) for j in range(3)]
    swing = np.degrees(np.abs(x[:, 3:5]))
    last = t >= t[-1] - RESIDUAL_WINDOW_S
    out["swing_max_deg"] = _floats(swing.max(axis=0))
    out["swing_residual_deg"] = _floats(swing[last].max(axis=0))
    v, u = data.values["command"], data.values["force"]
    umax = config.saturation.u_max_N
    out["u_command_max_abs_N"] = _floats(np.abs(v).max(axis=0)) if v.size else None
    out["u_applied_max_abs_N"] = _floats(np.abs(u).max(axis=0)) if u.size else None
    out["saturation_time_fraction"] = _floats((np.abs(v) > umax).mean(axis=0)) if v.size else None
    out["u_sign_changes_per_s"] = _sign_changes_per_s(data.times["force"], u) if u.size else None
    final, peak = {}, {}
    for short, key in NETWORKS:
        w = data.values.get(f"{key}_norm")
        if w is not None and w.size:
            final[short] = float(w[-1, 0])
            peak[short] = float(w.max())
    out["network_weight_norm_final"] = final
    out["network_weight_norm_max"] = peak
    d2 = data.values.get("disturbance_network")
    out["disturbance_estimate_final_N"] = _floats(d2[-1]) if d2 is not None and d2.size else None
    fr = data.values["friction"]
    out["friction_final_N"] = _floats(fr[-1]) if fr.size else None
    out["targets_reached"] = bool(data.status == "ok"
                                  and max(out["final_error_m"]) < SETTLE_TOL_M)
    out["force_within_limit"] = bool(u.size and np.abs(u).max() <= umax + 1e-9)
    out["swing_below_2deg"] = bool(max(out["swing_max_deg"]) < SWING_CLAIM_DEG)
    return out


def _line(ax, y, label=None):
    ax.axhline(y, color="0.35", lw=0.9, ls="--", label=label)


def plots(data: RunData, config: dg.Config, out_dir: Path) -> list:
    out_dir = Path(out_dir)
    files = []
    t = data.times["crane"]
    x = data.values["crane"]
    tr, r = data.times["reference"], data.values["reference"]
    target = config.reference.target_m
    units = ("x (bridge) [m]", "y (trolley) [m]", "l (rope) [m]")
    # positions against targets
    fig, axes = figure(3, f"{data.scenario}: actuated coordinates against targets (cf. paper Fig. 3)")
    for j, ax in enumerate(axes):
        ax.plot(t, x[:, j], lw=1.2, label=AXES[j])
        ax.plot(tr, r[:, j], "k--", lw=0.9, label=f"{AXES[j]} reference")
        ax.axhspan(target[j] - SETTLE_TOL_M, target[j] + SETTLE_TOL_M, color="tab:green",
                   alpha=0.2, label="target +/- 1 cm")
        ax.set_ylabel(units[j])
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "positions.png"))
    # swing angles
    fig, axes = figure(2, f"{data.scenario}: payload swing (cf. paper Fig. 4)")
    for j, (ax, name) in enumerate(zip(axes, ("phi (x-z plane)", "theta (out of plane)"))):
        ax.plot(t, np.degrees(x[:, 3 + j]), lw=1.1, label=name)
        _line(ax, SWING_CLAIM_DEG, "paper's 2 deg")
        _line(ax, -SWING_CLAIM_DEG)
        ax.set_ylabel(f"{name.split()[0]} [deg]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "swing.png"))
    # forces
    tv, v = data.times["command"], data.values["command"]
    tu, u = data.times["force"], data.values["force"]
    umax = config.saturation.u_max_N
    fig, axes = figure(3, f"{data.scenario}: forces before (v) and after (u) the saturation "
                          "(cf. paper Fig. 5)")
    for j, ax in enumerate(axes):
        if v.size:
            ax.plot(tv, v[:, j], color="tab:orange", lw=0.8, label="command v")
            ax.plot(tu, u[:, j], color="tab:blue", lw=1.0, label="applied u = sat(v)")
        _line(ax, umax, f"+/- {umax:g} N limit")
        _line(ax, -umax)
        lo, hi = (np.min(v[:, j]), np.max(v[:, j])) if v.size else (-umax, umax)
        ax.set_ylim(max(min(lo, -umax), -3 * umax) - 1.0, min(max(hi, umax), 3 * umax) + 1.0)
        ax.set_ylabel(f"force on {AXES[j]} [N]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "forces.png"))
    # network outputs
    nets = [(s, k) for s, k in NETWORKS if k in data.values and data.values[k].size]
    if nets:
        fig, axes = figure(4, f"{data.scenario}: network outputs and weights (cf. paper Fig. 6)")
        tf, fr = data.times["friction"], data.values["friction"]
        for j in range(3):
            ax = axes[j]
            for short, key in nets:
                ax.plot(data.times[key], data.values[key][:, j], lw=1.0,
                        label=f"{'delta1_hat' if short == 'saturation' else 'delta2_hat'} "
                              f"({short} net)")
            ax.plot(tf, fr[:, j], color="0.5", lw=0.7, label="true friction D")
            ax.set_ylabel(f"on {AXES[j]} [N]")
        for short, key in nets:
            axes[3].plot(data.times[f"{key}_norm"], data.values[f"{key}_norm"][:, 0], lw=1.0,
                         label=f"{short} net")
        axes[3].set_ylabel("||W_hat||_F [N]")
        axes[3].set_xlabel("time [s]")
        finish(fig, axes, data)
        files.append(save(fig, out_dir / "networks.png"))
    return files


def after_run(closed_loop, root_context, data: RunData, config: dg.Config) -> None:
    """Add the rope to the Meshcat recording and put ``replay.html`` in data.files."""
    replay = closed_loop.systems.get("replay")
    if replay is None:
        return
    t, x = data.times["crane"], data.values["crane"]
    dg.add_rope(replay, t, x)
    data.files["replay.html"] = replay.html()


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                after_run=after_run,
                description="3-D overhead crane, adaptive HJI sliding mode with two RBF "
                            "networks, 15 N actuators (paper 004)")
