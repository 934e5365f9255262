"""Scenario family ``short_period_abnc``: metrics and the paper's Fig. 3 views."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from neuroadapt.diagrams import short_period_abnc as dg
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import failure_windows, rms, windowed
from neuroadapt.scenarios.plotting import figure, finish, save
from neuroadapt.systems.networks import growing_rbf as grbf

FIG3C_TIMES_S = (0.0, 150.0, 250.0, 500.0)


def _network_layout(config: dg.Config, key: str) -> grbf.Layout:
    net = getattr(config.controller, key)
    return grbf.Layout(3, 1, net.n_max)


def metrics(data: RunData, config: dg.Config) -> dict:
    """alpha tracking (nrmse = rms(alpha - alpha_d) / rms(alpha_d)) in the windows before
    and after each failure (``config.windows``), extremes and neuron counts."""
    t = data.times["aircraft"]
    alpha = data.column("aircraft", "alpha")
    alpha_d = np.interp(t, data.times["alpha_command"], data.column("alpha_command", "alpha_d"))
    elev = data.values["elevators"]
    wins = failure_windows(data.event_times, data.duration_s, config.windows.settle_s,
                           config.windows.recovery_s)

    def nrmse(m):
        den = rms(alpha_d[m])
        return rms(alpha[m] - alpha_d[m]) / den if m.any() and den > 0 else None

    values, reasons = windowed("alpha_nrmse", wins, t, nrmse, data.sim_time_s)
    out = dict(values)
    out["windows_s"] = {w.name: [w.t0, w.t1] for w in wins}
    if reasons:
        out["null_reasons"] = reasons
    out.update({
        "alpha_max_abs_deg": math.degrees(float(np.max(np.abs(alpha)))) if alpha.size else None,
        "elevator_max_abs_deg": math.degrees(float(np.max(np.abs(elev)))) if elev.size else None,
        "elevator_command_max_abs_deg": math.degrees(float(np.max(np.abs(
            data.values["elevator_command"])))) if elev.size else None,
    })
    if isinstance(config.controller, dg.Abnc):
        out["neurons"] = {name: int(data.values[f"{key}_parameters"][-1, 0])
                          for name, key in (("NN1", "nn1"), ("NN2", "nn2"))
                          if data.values[f"{key}_parameters"].size}
    else:
        out["neurons"] = {}
    return out


def plots(data: RunData, config: dg.Config, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    files = []
    t = data.times["aircraft"]
    # Fig. 3a: alpha, alpha_d and the elevators
    fig, (ax1, ax2) = figure(2, f"{data.scenario}: angle of attack and elevators (cf. paper Fig. 3a)")
    ax1.plot(data.times["alpha_command"], np.degrees(data.column("alpha_command", "alpha_d")),
             "k--", lw=1, label=r"$\alpha_d$")
    ax1.plot(t, np.degrees(data.column("aircraft", "alpha")), lw=1, label=r"$\alpha$")
    ax1.set_ylabel("angle of attack [deg]")
    te = data.times["elevators"]
    ax2.plot(te, np.degrees(data.column("elevators", "elevator_left")), lw=1, label="left elevator")
    ax2.plot(te, np.degrees(data.column("elevators", "elevator_right")), lw=1, label="right elevator")
    ax2.set_ylabel("elevator [deg]")
    ax2.set_xlabel("time [s]")
    finish(fig, (ax1, ax2), data)
    files.append(save(fig, out_dir / "fig3a_alpha_elevators.png"))
    if not isinstance(config.controller, dg.Abnc):
        return files
    # Fig. 3b: network parameter histories
    fig, axes = figure(3, f"{data.scenario}: network parameters (cf. paper Fig. 3b)")
    for key, label in (("nn1", "NN1 (q -> elevator)"), ("nn2", "NN2 (alpha -> q_d)")):
        lay = _network_layout(config, key)
        tp = data.times[f"{key}_parameters"]
        Z = data.values[f"{key}_parameters"]
        if Z.size == 0:
            continue
        neurons = Z[:, lay.neurons].reshape(len(tp), lay.N, lay.row)
        axes[0].plot(tp, Z[:, lay.bias][:, 0], lw=1, label=label)
        axes[1].plot(tp, np.linalg.norm(neurons[:, :, 0], axis=1), lw=1, label=label)
        axes[2].plot(tp, Z[:, 0], lw=1, label=label)
    axes[0].set_ylabel("bias W0 [output unit]")
    axes[1].set_ylabel("weight norm ||W||")
    axes[2].set_ylabel("neurons [-]")
    axes[2].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "fig3b_network_parameters.png"))
    # Fig. 3c: NN2 function against v2 at four instants, over the inputs seen in the run
    X = data.values["nn2_input"]
    tp = data.times["nn2_parameters"]
    Z = data.values["nn2_parameters"]
    if X.size and Z.size:
        lay = _network_layout(config, "nn2")
        fig, axes = figure(1, f"{data.scenario}: NN2 output against v2 (cf. paper Fig. 3c)")
        ax = axes[0]
        for ts in FIG3C_TIMES_S:
            if ts > data.sim_time_s + 1e-9:
                continue
            i = int(np.searchsorted(tp, ts, side="right") - 1)
            y = grbf.evaluate_many(Z[max(i, 0)], X, lay)[:, 0]
            ax.plot(X[:, 0], y, ".", ms=1.5, label=f"t = {ts:g} s")
        ax.set_xlabel("v2 [rad/s]")
        ax.set_ylabel("NN2 output q_d [rad/s]")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, markerscale=6,
                  frameon=False)
        files.append(save(fig, out_dir / "fig3c_nn2_function.png"))
    return files


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                description="ABNC / NDI on the linear short-period model (paper 000, Sec. II.E)")
