# Ablation of the two-link arm design (paper 002): which part earns its place.
# Controllers over the same draws, each as its shipped scenario (own gains and remedies):
# the adaptive RBF law (manipulator-rbf), the Elman compensator (manipulator-elman) and the
# nominal-model controller without a network (manipulator-nominal).
# Variants (8): the controller's model error fraction e (its masses and inertias (1 - e)
# times the true ones; e = 0.6 in the paper, e = 0 an exact model) x a factor 1 (the paper)
# or 3 on the disturbance d1, d2, d3 = 2, 3, 6.  Initial state q0 = [0.6, 0.3] rad (the paper).
description: "Arm ablation: RBF vs Elman vs nominal, model error 0 .. 0.9 x disturbance x1 / x3"
base: manipulator-rbf
set: [config.replay=null]           # no Meshcat replay per sample (it opens a local port)
controllers:
  - {name: rbf}
  - {name: elman, scenario: manipulator-elman}
  - {name: nominal, scenario: manipulator-nominal}
vary:
  - name: model_error
    keys: [config.model_scale]
    scale: [-1.0]
    offset: [1.0]
    values: [0.0, 0.3, 0.6, 0.9]
  - name: disturbance_scale
    keys: [config.disturbance.d1, config.disturbance.d2, config.disturbance.d3]
    scale: [2.0, 3.0, 6.0]
    values: [1.0, 3.0]
seed_samples: false                # the arm loop has no random element
# settle_time_s is last: the chart draws the first three, and a run that never settles has no
# settle time (a bar over the few that do would read as the best)
metrics: ["joint_rms_error_rad[0]", "joint_rms_error_rad[1]", "joint_max_abs_error_rad[0]", settle_time_s]
success: {metric: settle_time_s, max: 15.0}
