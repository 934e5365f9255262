"""Scenario family ``rbv``: metrics of spec rbv.md Section 7 and the paper's Fig. 8 views."""
import math
from pathlib import Path

import numpy as np

from neuroadapt.diagrams import rbv as dg
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import rms
from neuroadapt.scenarios.plotting import figure, finish, legend_outside, save

ANGLES = (("alpha", 0), ("beta", 1), ("bank", 2))
LAST_S = 10.0


def _f(x):
    return None if x is None else float(x)


def attitude_errors(data: RunData, reference: str = "reference"):
    """(t, e (n, 3) [deg]) = Omega_ref - Omega with the bank error wrapped, on the vehicle log."""
    t = data.times["vehicle"]
    x = data.values["vehicle"][:, 6:9]
    r = data.values[reference]
    n = min(len(t), len(r))
    e = np.degrees(r[:n] - x[:n])
    e[:, 2] = (e[:, 2] + 180.0) % 360.0 - 180.0
    return t[:n], e


def settled_mask(t, config: dg.Config, duration_s: float):
    """Each command segment minus its first ``settle_s`` seconds (spec 7); a moment
    perturbation onset starts a new segment."""
    starts = sorted(set(list(config.command.times_s)
                        + ([config.plant.perturbation_onset_s]
                           if config.plant.perturbation_onset_s > 0 else [])))
    ends = starts[1:] + [duration_s]
    m = np.zeros(len(t), bool)
    for a, b in zip(starts, ends):
        m |= (t >= a + config.settle_s) & (t < b)
    return m


def _max_abs(x):
    return float(np.max(np.abs(x))) if x.size else None


def metrics(data: RunData, config: dg.Config) -> dict:
    out = {}
    t, e = attitude_errors(data)
    if t.size == 0:
        return {"null_reason": "no samples"}
    ms = settled_mask(t, config, data.duration_s)
    _, ec = attitude_errors(data, "command")
    for name, i in ANGLES:
        out[f"{name}_error_rms_deg"] = rms(e[:, i])
        out[f"{name}_error_max_deg"] = _max_abs(e[:, i])
        out[f"{name}_error_rms_settled_deg"] = rms(e[ms, i]) if ms.any() else None
        out[f"{name}_error_max_settled_deg"] = _max_abs(e[ms, i]) if ms.any() else None
        out[f"{name}_error_vs_command_rms_deg"] = rms(ec[:, i])
    onset = config.plant.perturbation_onset_s
    if onset > 0:
        m = (t >= onset) & (t < onset + 5.0)
        out["alpha_error_max_onset_5s_deg"] = _max_abs(e[m, 0]) if m.any() else None
        out["alpha_error_mean_abs_onset_5s_deg"] = float(np.mean(np.abs(e[m, 0]))) if m.any() else None
    m = t >= data.duration_s - 7.0
    out["alpha_error_mean_abs_last_7s_deg"] = (float(np.mean(np.abs(e[m, 0])))
                                               if m.any() and data.sim_time_s >= data.duration_s - 1e-9
                                               else None)
    # rate loop
    x = data.values["vehicle"]
    wd = data.values["rate_reference"]
    n = min(len(x), len(wd))
    ew = np.degrees(wd[:n] - x[:n, 9:12])
    out["rate_error_rms_deg_s"] = [rms(ew[:, i]) for i in range(3)]
    out["rate_error_max_deg_s"] = [_max_abs(ew[:, i]) for i in range(3)]
    # moments
    Mc = data.values["moment_command"]
    tm = data.times["moment_command"]
    lim = np.asarray(config.rcs.max_moment_Nm)
    out["moment_command_max_Nm"] = [_max_abs(Mc[:, i]) for i in range(3)]
    out["moment_saturation_fraction"] = (np.abs(Mc) >= lim).mean(axis=0).tolist() if Mc.size else None
    out["moment_saturation_time_s"] = ((np.abs(Mc) >= lim).sum(axis=0) * config.log_period_s).tolist()
    out["control_effort_Nm_s"] = (np.trapezoid(np.abs(Mc), tm, axis=0).tolist()
                                  if len(tm) > 1 else None)
    # network
    nn = "weight_norms" in data.values
    last = None
    if nn:
        tw = data.times["weight_norms"]
        W = data.values["weight_norms"]
        last = tw >= data.duration_s - LAST_S
        early = tw < data.duration_s - LAST_S
        for key, i in (("W_norm", 0), ("V_norm", 1), ("V_drift_norm", 2)):
            out[f"{key}_max"] = _max_abs(W[:, i])
            out[f"{key}_max_last_10s"] = _max_abs(W[last, i]) if last.any() else None
            out[f"{key}_max_before_last_10s"] = _max_abs(W[early, i]) if early.any() else None
            out[f"{key}_final"] = float(W[-1, i]) if W.size else None
        out["v_ad_max"] = _max_abs(np.linalg.norm(data.values["v_ad"], axis=1))
    else:
        for key in ("W_norm", "V_norm", "V_drift_norm"):
            for suffix in ("max", "max_last_10s", "max_before_last_10s", "final"):
                out[f"{key}_{suffix}"] = None
        out["v_ad_max"] = None
    if "psi" in data.values:
        tp = data.times["psi"]
        psi = data.values["psi"][:, 0]
        lp, ep = tp >= data.duration_s - LAST_S, tp < data.duration_s - LAST_S
        out["psi_max"] = _max_abs(psi)
        out["psi_max_last_10s"] = _max_abs(psi[lp]) if lp.any() else None
        out["psi_max_before_last_10s"] = _max_abs(psi[ep]) if ep.any() else None
        out["psi_final"] = float(psi[-1]) if psi.size else None
        out["v_rb_max"] = _max_abs(np.linalg.norm(data.values["v_rb"], axis=1))
    else:
        for suffix in ("max", "max_last_10s", "max_before_last_10s", "final"):
            out[f"psi_{suffix}"] = None
        out["v_rb_max"] = None
    if nn and out["W_norm_max_last_10s"] is not None and out["W_norm_max_before_last_10s"] is not None:
        grow = out["W_norm_max_last_10s"] > out["W_norm_max_before_last_10s"]
        if out["psi_max_last_10s"] is not None and out["psi_max_before_last_10s"] is not None:
            grow = grow or out["psi_max_last_10s"] > out["psi_max_before_last_10s"]
        out["weights_growing_last_10s"] = bool(grow)
    else:
        out["weights_growing_last_10s"] = None
    # flags (spec 7)
    alpha = np.degrees(x[:, 6])
    beta = np.degrees(x[:, 7])
    air = data.values["air_data"]
    out["flag_nonfinite"] = bool(not np.all(np.isfinite(x)))
    out["flag_beta_over_5deg"] = bool(np.any(np.abs(beta) > 5.0))
    out["flag_alpha_outside_fit_range"] = bool(np.any((alpha < -1.0) | (alpha > 12.0)))
    out["flag_mach_outside_3_15"] = bool(np.any((air[:, 1] < 3.0) | (air[:, 1] > 15.0)))
    out["flag_fit_range_exceeded"] = bool(np.any(air[:, 2] > 0.5))
    out["beta_max_abs_deg"] = _max_abs(beta)
    out["mach_range"] = [float(air[:, 1].min()), float(air[:, 1].max())]
    out["qbar_max_Pa"] = float(air[:, 0].max())
    out["altitude_final_m"] = float(x[-1, 2])
    return out


# ---------------------------------------------------------------- plots (paper Fig. 8 layout)
def attitude_axes(axes, data: RunData, label: str, style="-", with_reference=True):
    """alpha, beta, mu panels: command (dashed), reference (dotted), response."""
    tv = data.times["vehicle"]
    x = data.values["vehicle"]
    for i, (ax, sym) in enumerate(zip(axes, (r"\alpha", r"\beta", r"\mu"))):
        if with_reference:
            ax.plot(data.times["command"], np.degrees(data.values["command"][:, i]), "k--", lw=0.8,
                    label=f"${sym}_c$ command")
            ax.plot(data.times["reference"], np.degrees(data.values["reference"][:, i]), ":",
                    color="0.4", lw=1.2, label=f"${sym}_d$ reference")
        ax.plot(tv, np.degrees(x[:, 6 + i]), style, lw=1, label=f"${sym}$ {label}")


def plots(data: RunData, config: dg.Config, out_dir: Path) -> list:
    out_dir = Path(out_dir)
    files = []
    nn = isinstance(config.controller, dg.Nn)
    label = "nn" if nn else "NDI baseline"
    # (a)-(c) attitude, (d) errors
    fig, axes = figure(4, f"{data.scenario}: attitude tracking (cf. paper Fig. 8)")
    attitude_axes(axes[:3], data, label)
    for ax, yl in zip(axes, ("angle of attack [deg]", "sideslip [deg]", "bank angle [deg]")):
        ax.set_ylabel(yl)
    t, e = attitude_errors(data)
    for i, name in enumerate((r"$e_\alpha$", r"$e_\beta$", r"$e_\mu$")):
        axes[3].plot(t, e[:, i], lw=0.8, label=name)
    axes[3].set_ylabel("error vs reference [deg]")
    axes[3].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "fig8_attitude.png"))
    # weight norms and psi
    if nn:
        fig, axes = figure(3, f"{data.scenario}: network weights and robust gain (cf. paper Fig. 8)")
        tw = data.times["weight_norms"]
        W = data.values["weight_norms"]
        axes[0].plot(tw, W[:, 0], lw=1, label=r"$\|\hat W\|_F$")
        axes[0].set_ylabel(r"$\|\hat W\|_F$ [-]")
        axes[1].plot(tw, W[:, 2], lw=1, color="tab:orange",
                     label=r"$\|\hat V - V_0\|_F$" + f"\n" + r"($\|\hat V\|_F$ "
                     + f"{W[:, 1].min():.3f}...{W[:, 1].max():.3f})")
        axes[1].set_ylabel(r"$\|\hat V - V_0\|_F$ [-]")
        if "psi" in data.values:
            axes[2].plot(data.times["psi"], data.values["psi"][:, 0], lw=1, label=r"$\psi$")
        axes[2].plot(data.times["v_ad"], np.linalg.norm(data.values["v_ad"], axis=1), lw=0.8,
                     label=r"$\|v_{ad}\|$ [rad/s$^2$]")
        if "v_rb" in data.values:
            axes[2].plot(data.times["v_rb"], np.linalg.norm(data.values["v_rb"], axis=1), lw=0.6,
                         alpha=0.7, label=r"$\|v_{rb}\|$ [rad/s$^2$]")
        axes[2].set_ylabel(r"$\psi$, $\|v\|$ [rad/s$^2$]")
        axes[2].set_xlabel("time [s]")
        finish(fig, axes, data)
        files.append(save(fig, out_dir / "fig8_weights.png"))
    # moments
    fig, axes = figure(3, f"{data.scenario}: moment command M_c and RCS moment")
    lim = config.rcs.max_moment_Nm
    for i, (ax, axis) in enumerate(zip(axes, ("roll", "pitch", "yaw"))):
        ax.plot(data.times["moment_command"], data.values["moment_command"][:, i] / 1e6, lw=0.8,
                label="$M_c$ command")
        ax.plot(data.times["moment"], data.values["moment"][:, i] / 1e6, lw=0.8,
                label="$M_{act}$ (RCS)")
        ax.axhline(lim[i] / 1e6, color="0.4", ls="--", lw=0.7)
        ax.axhline(-lim[i] / 1e6, color="0.4", ls="--", lw=0.7, label="limit")
        ax.set_ylabel(f"{axis} moment [MN m]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "moments.png"))
    # flight condition
    fig, axes = figure(4, f"{data.scenario}: flight condition")
    tv = data.times["vehicle"]
    x = data.values["vehicle"]
    air = data.values["air_data"]
    ta = data.times["air_data"]
    axes[0].plot(tv, x[:, 2] / 1e3, lw=1, label="h")
    axes[0].set_ylabel("altitude [km]")
    axes[1].plot(tv, x[:, 3], lw=1, label="V")
    axes[1].set_ylabel("speed [m/s]")
    axes[2].plot(ta, air[:, 1], lw=1, label="Mach")
    axes[2].set_ylabel("Mach [-]")
    axes[3].plot(ta, air[:, 0] / 1e3, lw=1, label=r"$\bar q$")
    axes[3].set_ylabel("dynamic pressure [kPa]")
    axes[3].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "flight_condition.png"))
    return files


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                description="RBV attitude: two-time-scale NDI + SHL network + robust term, "
                            "laws (44), moment perturbation (paper 001)")
