# Ablation of the short-period ABNC (paper 000, Sec. II.E, Fig. 3): which part earns its place.
# Controllers over the same draws: the ABNC as published (growing RBF networks, n_max = 20),
# bias-only networks (n_max = 0: each network is its bias weight, no neurons), the ABNC with
# the integral term on the alpha stage, and the NDI baseline (exact inverse of the nominal
# model).  Variants (6): the left-elevator hardover time (150, 250, 350 s; each run ends
# 100 s after it) x the plant: the paper's short-period matrix A, or a stated model error the
# controllers do not know (M_alpha 0.81 -> 2.5 1/s^2, pitch damping M_q -0.65 -> -0.30 1/s:
# a more unstable, less damped airframe).  The model-error row is the stated search for a
# condition where the neurons earn their place (issue 17, section 2).
description: "Short-period ablation: ABNC vs bias-only networks vs ABNC + integral vs NDI, failure time x model error"
base: short-period
controllers:
  - {name: abnc}
  - {name: bias-only, set: [config.controller.nn1.n_max=0, config.controller.nn2.n_max=0]}
  - {name: abnc-integral, scenario: short-period-integral}
  - {name: ndi, scenario: short-period-ndi}
vary:
  - name: failure_time_s
    keys: ["config.failures[0].time_s", duration_s]
    offset: [0.0, 100.0]
    values: [150, 250, 350]
  - name: plant
    keys: [config.plant.A]
    choices: ["[[-0.6485, 0.8883], [0.8122, -0.6491]]", "[[-0.6485, 0.8883], [2.5, -0.3]]"]
seed_samples: false                # the short-period loop has no random element
metrics: [alpha_nrmse_pre_failure, alpha_nrmse_post_failure]
success: {metric: alpha_nrmse_post_failure, max: 0.5}
