# Failure envelope of the short-period ABNC (paper 000, Sec. II.E): left elevator
# failure time x hardover position x failure mode, for ABNC, ABNC with the integral
# term and the NDI baseline over the same 40 draws (120 samples).
# Shortened runs: each run ends 100 s after its failure (duration_s = t_f + 100), and
# the pre-failure window starts at 50 s (windows.settle_s = 50) so that t_f = 100 s
# still has one; the post-failure window is [t_f + 20, t_f + 100] s (two command cycles).
# A 'stuck' surface holds the position it has at t_f: position_deg does not act, so
# the five stuck cells of one failure time are the same run (an in-table repeatability check).
description: "Short-period ABNC vs ABNC+integral vs NDI: failure time x hardover position x mode (runs end t_f + 100 s)"
base: short-period
set: [config.windows.settle_s=50]
controllers:
  - {name: abnc}
  - {name: abnc-integral, scenario: short-period-integral}
  - {name: ndi, scenario: short-period-ndi}
vary:
  - name: failure_time_s
    keys: ["config.failures[0].time_s", duration_s]
    offset: [0.0, 100.0]
    values: [100, 200, 300, 400]
  - {name: position_deg, keys: ["config.failures[0].position_deg"], values: [-20, -10, 0, 10, 20]}
  - {name: mode, keys: ["config.failures[0].mode"], choices: [hardover, stuck]}
seed_samples: false                # the short-period loop has no random element
metrics: [alpha_nrmse_post_failure, alpha_nrmse_pre_failure]
# Success = stable (status ok: alpha stays within +-90 deg) AND tracking after the
# failure: alpha_nrmse_post_failure <= 0.5 (the error's rms at most half the command's).
success: {metric: alpha_nrmse_post_failure, max: 0.5}
envelope:
  - {x: failure_time_s, y: position_deg, metric: success, by: mode}
  - {x: failure_time_s, y: position_deg, metric: alpha_nrmse_post_failure, by: mode}
