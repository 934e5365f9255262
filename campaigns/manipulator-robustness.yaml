# Robustness of paper 002's two-link arm controllers: the controller's model error
# fraction (its masses and inertias are (1 - e) times the true ones; e = 0.6 in the
# paper), the size of the disturbance d = d1 + d2 e + d3 e_dot (a factor on the
# paper's d1, d2, d3 = 2, 3, 6) and the initial state.  RBF, Elman and the nominal
# baseline, each as its shipped scenario (manipulator-rbf, manipulator-elman,
# manipulator-nominal: their own gains and remedies), over the same 30 draws.
# Success: the run stays in its envelope and settles (every joint error below
# 0.01 rad for good) within 15 s of the 20 s run.
description: "Two-link arm, RBF vs Elman vs nominal: model error 0.2-0.9 x disturbance scale 0.5-3 x initial state (Monte Carlo)"
base: manipulator-rbf
set: [config.replay=null]           # no Meshcat replay per sample (it opens a local port)
controllers:
  - {name: rbf}
  - {name: elman, scenario: manipulator-elman}
  - {name: nominal, scenario: manipulator-nominal}
vary:
  - name: initial_state_rad
    keys: [config.q0_rad]
    choices: ["[0.6, 0.3]", "[1.0, 1.0]", "[0.0, 0.0]"]
  - name: model_error
    keys: [config.model_scale]
    scale: [-1.0]
    offset: [1.0]
    distribution: !Uniform {min: 0.2, max: 0.9}
  - name: disturbance_scale
    keys: [config.disturbance.d1, config.disturbance.d2, config.disturbance.d3]
    scale: [2.0, 3.0, 6.0]
    distribution: !Uniform {min: 0.5, max: 3.0}
num_samples: 10
random_seed: 2026
seed_samples: true
metrics: [settle_time_s, "joint_rms_error_rad[0]", "joint_rms_error_rad[1]"]
success: {metric: settle_time_s, max: 15.0}
envelope:
  - {x: model_error, y: disturbance_scale, metric: success}
  - {x: model_error, y: disturbance_scale, metric: "joint_rms_error_rad[0]", by: initial_state_rad}
