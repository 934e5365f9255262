"""Scenario family ``helicopter``: paper 003's prescribed-performance attitude loop.

Metrics (metrics.json), all from the logs:

* ``tracking_error_max_rad``, ``tracking_error_rms_last5s_rad`` : per axis [phi, theta, psi],
  from the plant log (``plant_log_period_s``, faster than the controller);
* ``inside_envelope`` : every error inside (-alpha_lo rho(t), alpha_up rho(t)) at every
  plant-log instant; ``envelope_margin_min_rad`` : the smallest distance to the envelope
  (negative = violated); ``envelope_margin_min_per_axis_rad``;
* ``v_c_max_abs`` : max |v_c| per channel [a rad, b rad, T_T N];
* ``nn_weight_norm_max`` : max ||W||_F (null without network);
* ``dob_estimate_error_rms`` : rms(chi_hat - chi_true) per axis over the run, chi_true = h + d
  in the controller's units (N m under the printed law, I^-1 (h + d) under the consistent
  one), sampled where chi_hat is logged (null without DOB); ``dob_estimate_error_rms_last5s``
  the same over the last 5 s (after the initial transient);
  ``compensation_error_rms`` : the same for chi_hat + eta^-1 W^T S (what stage 2 cancels).
"""
from pathlib import Path

import numpy as np

from neuroadapt.diagrams import helicopter as dg
from neuroadapt.scenarios.family import Family, RunData
from neuroadapt.scenarios.metrics import rms
from neuroadapt.scenarios.plotting import figure, finish, save
from neuroadapt.systems.helicopter.prescribed_performance import envelope

AXES = ("phi", "theta", "psi")
RATES = ("p", "q", "r")


def _errors(data: RunData):
    t = data.times["state"]
    x = data.values["state"][:, :3]
    ref = data.values["reference"]
    n = min(len(t), len(ref))
    return t[:n], x[:n] - ref[:n]


def _rho(t, config: dg.Config):
    rho, _ = envelope(np.asarray(t)[:, None], config.envelope)
    return rho


def _true_chi(data: RunData, config: dg.Config, t_at):
    tl = data.times["lumped_disturbance"]
    hd = data.values["lumped_disturbance"]
    out = np.column_stack([np.interp(t_at, tl, hd[:, j]) for j in range(3)])
    if config.law == "consistent":
        out = out / np.asarray(config.plant.inertia_kg_m2)[None, :]
    return out


def _finite(v):
    """JSON-safe: non-finite numbers (a diverged run) become null."""
    if isinstance(v, list):
        return [_finite(x) for x in v]
    if isinstance(v, float) and not np.isfinite(v):
        return None
    return v


def metrics(data: RunData, config: dg.Config) -> dict:
    with np.errstate(all="ignore"):
        out = _metrics(data, config)
    return {k: _finite(v) for k, v in out.items()}


def _metrics(data: RunData, config: dg.Config) -> dict:
    t, err = _errors(data)
    out: dict = {}
    if t.size == 0:
        return {"tracking_error_max_rad": None, "tracking_error_rms_last5s_rad": None,
                "inside_envelope": False, "envelope_margin_min_rad": None}
    rho = _rho(t, config)
    lo = np.asarray(config.envelope.alpha_lower)[None, :] * rho
    up = np.asarray(config.envelope.alpha_upper)[None, :] * rho
    margin = np.minimum(up - err, err + lo)
    last = t >= data.sim_time_s - 5.0
    out["tracking_error_max_rad"] = [float(v) for v in np.max(np.abs(err), axis=0)]
    out["tracking_error_rms_last5s_rad"] = [rms(err[last, j]) for j in range(3)]
    out["inside_envelope"] = bool(np.all(np.isfinite(margin)) and np.all(margin > 0)
                                  and data.status == "ok")
    out["envelope_margin_min_rad"] = float(np.min(margin))
    out["envelope_margin_min_per_axis_rad"] = [float(v) for v in np.min(margin, axis=0)]
    out["envelope_margin_min_time_s"] = float(t[int(np.argmin(np.min(margin, axis=1)))])
    out["envelope_checked_samples"] = int(t.size)
    v = data.values["v_c"]
    out["v_c_max_abs"] = [float(x) for x in np.max(np.abs(v), axis=0)] if v.size else None
    if "nn_weight_norm" in data.values and data.values["nn_weight_norm"].size:
        out["nn_weight_norm_max"] = float(np.max(data.values["nn_weight_norm"]))
    else:
        out["nn_weight_norm_max"] = None
    if "dob_estimate" in data.values and data.values["dob_estimate"].size:
        td, chi = data.times["dob_estimate"], data.values["dob_estimate"]
        true = _true_chi(data, config, td)
        out["dob_estimate_error_rms"] = [rms(chi[:, j] - true[:, j]) for j in range(3)]
        late = td >= data.sim_time_s - 5.0
        out["dob_estimate_error_rms_last5s"] = [rms(chi[late, j] - true[late, j]) for j in range(3)]
        out["true_lumped_disturbance_rms"] = [rms(true[:, j]) for j in range(3)]
        comp = chi.copy()
        if "nn_output" in data.values and data.values["nn_output"].size:
            nn = data.values["nn_output"]
            m = min(len(nn), len(comp))
            comp = comp[:m] + nn[:m]
            true = true[:m]
        out["compensation_error_rms"] = [rms(comp[:, j] - true[:, j]) for j in range(3)]
    else:
        out["dob_estimate_error_rms"] = None
        out["dob_estimate_error_rms_last5s"] = None
        out["compensation_error_rms"] = None
    return out


def plots(data: RunData, config: dg.Config, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    files = []
    t, err = _errors(data)
    if t.size == 0:
        return files
    rho = _rho(t, config)
    lo = np.asarray(config.envelope.alpha_lower)[None, :] * rho
    up = np.asarray(config.envelope.alpha_upper)[None, :] * rho
    law = f"{config.law} law, {1.0 / config.period_s:g} Hz"

    fig, axes = figure(3, f"{data.scenario}: tracking errors inside the prescribed envelope ({law})")
    for j, ax in enumerate(axes):
        ax.fill_between(t, -lo[:, j], up[:, j], color="0.9", label=r"envelope $\pm\rho(t)$")
        ax.plot(t, up[:, j], "k--", lw=0.8)
        ax.plot(t, -lo[:, j], "k--", lw=0.8)
        ax.plot(t, err[:, j], lw=1, label=f"{AXES[j]} - {AXES[j]}_r")
        ax.set_ylabel(f"error {AXES[j]} [rad]")
        ax.set_ylim(-1.1 * max(lo[:, j].max(), np.abs(err[:, j]).max()),
                    1.1 * max(up[:, j].max(), np.abs(err[:, j]).max()))
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "tracking_errors_envelope.png"))

    # zoom on the last part, where rho is near rho_inf
    fig, axes = figure(3, f"{data.scenario}: tracking errors, t >= 3 s (envelope near rho_inf)")
    m = t >= 3.0
    for j, ax in enumerate(axes):
        ax.plot(t[m], up[m, j], "k--", lw=0.8, label=r"$\pm\rho(t)$")
        ax.plot(t[m], -lo[m, j], "k--", lw=0.8)
        ax.plot(t[m], err[m, j], lw=1, label=f"{AXES[j]} - {AXES[j]}_r")
        ax.set_ylabel(f"error {AXES[j]} [rad]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "tracking_errors_zoom.png"))

    fig, axes = figure(3, f"{data.scenario}: attitude against reference (cf. paper Figs. 1-3)")
    ts, x = data.times["state"], data.values["state"]
    tr, r = data.times["reference"], data.values["reference"]
    for j, ax in enumerate(axes):
        ax.plot(tr, r[:, j], "k--", lw=1, label=f"{AXES[j]}_r")
        ax.plot(ts, x[:, j], lw=1, label=AXES[j])
        ax.set_ylabel(f"{AXES[j]} [rad]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "attitude_reference.png"))

    fig, axes = figure(3, f"{data.scenario}: body rates and virtual rate command (cf. Figs. 4-6)")
    tw, w = data.times["virtual_rate"], data.values["virtual_rate"]
    for j, ax in enumerate(axes):
        ax.step(tw, w[:, j], "k--", lw=0.8, where="post", label=f"{RATES[j]}* (64)")
        ax.plot(ts, x[:, 3 + j], lw=1, label=RATES[j])
        ax.set_ylabel(f"{RATES[j]} [rad/s]")
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "rates.png"))

    fig, axes = figure(3, f"{data.scenario}: control v_c = [a, b, T_T] (cf. paper Figs. 7-9)")
    tv, v = data.times["v_c"], data.values["v_c"]
    for j, (ax, lab) in enumerate(zip(axes, data.signals["v_c"])):
        ax.step(tv, v[:, j], lw=1, where="post", label=lab.split(" [")[0])
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("time [s]")
    finish(fig, axes, data)
    files.append(save(fig, out_dir / "control_v_c.png"))

    if "dob_estimate" in data.values and data.values["dob_estimate"].size:
        td, chi = data.times["dob_estimate"], data.values["dob_estimate"]
        tl = data.times["lumped_disturbance"]
        true = _true_chi(data, config, tl)
        unit = "N m" if config.law == "printed" else "rad/s^2"
        what = "h + d" if config.law == "printed" else "I^-1 (h + d)"
        fig, axes = figure(3, f"{data.scenario}: DOB estimate against the true lumped term {what}")
        for j, ax in enumerate(axes):
            ax.plot(tl, true[:, j], "k", lw=1, label=f"true {what}")
            ax.step(td, chi[:, j], lw=1, where="post", label=r"$\hat\chi$ (67)")
            if "nn_output" in data.values and data.values["nn_output"].size:
                nn = data.values["nn_output"]
                mm = min(len(nn), len(chi))
                ax.step(td[:mm], chi[:mm, j] + nn[:mm, j], lw=0.8, where="post",
                        label=r"$\hat\chi + \eta^{-1}W^TS$")
            ax.set_ylabel(f"axis {RATES[j]} [{unit}]")
            lim = 3.0 * max(np.percentile(np.abs(true[:, j]), 99), 0.5)
            ax.set_ylim(-lim, lim)
        axes[-1].set_xlabel("time [s]")
        finish(fig, axes, data)
        files.append(save(fig, out_dir / "dob_estimate.png"))

    if "nn_weight_norm" in data.values and data.values["nn_weight_norm"].size:
        fig, axes = figure(2, f"{data.scenario}: RBF network (66)")
        tn = data.times["nn_weight_norm"]
        axes[0].plot(tn, data.values["nn_weight_norm"][:, 0], lw=1, label=r"$\|\hat W\|_F$")
        axes[0].set_ylabel("weight norm [-]")
        nn = data.values["nn_output"]
        for j in range(3):
            axes[1].plot(data.times["nn_output"], nn[:, j], lw=1, label=f"axis {RATES[j]}")
        axes[1].set_ylabel(r"$\eta^{-1}W^TS$ [" + ("N m" if config.law == "printed" else "rad/s^2") + "]")
        axes[1].set_xlabel("time [s]")
        finish(fig, axes, data)
        files.append(save(fig, out_dir / "nn_weight_norm.png"))
    return files


def analysis(config: dg.Config) -> str:
    """A and B of (61) as read, det A and the hover trim."""
    from neuroadapt.plants.helicopter import hover_trim, rotor_matrices
    A, B = rotor_matrices(config.plant)
    v = hover_trim(config.plant)
    lines = ["# Helicopter rotor model (61) as read", "",
             f"T_R = m g = {config.plant.main_rotor_thrust_N:.3f} N", "",
             "A (rows: roll, pitch, yaw torque; columns: a [rad], b [rad], T_T [N]):", ""]
    lines += ["    " + "  ".join(f"{x:9.4f}" for x in row) for row in A]
    lines += ["", "B = [" + ", ".join(f"{x + 0.0:.4f}" for x in B) + "] N m",
              f"det A = {np.linalg.det(A):.4f}  (invertible)", "",
              f"hover trim A^-1 (-B): a = {v[0]:.5f} rad, b = {v[1]:.5f} rad, T_T = {v[2]:.4f} N"]
    return "\n".join(lines) + "\n"


FAMILY = Family(config_type=dg.Config, build=dg.build, metrics=metrics, plots=plots,
                analysis=analysis,
                description="Unmanned-helicopter attitude: prescribed-performance backstepping "
                            "with RBF network and DOB, time-delay term (paper 003)")
