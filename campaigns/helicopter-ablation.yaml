# Ablation of the helicopter design (paper 003): which part earns its place.
# Controllers over the same draws: the full design (RBF network + disturbance observer, the
# printed gains), DOB only (nn: null), RBF only (dob: null), neither (plain prescribed-
# performance backstepping), and the stated condition searched for the network (issue 17,
# section 2): with the printed adaptation gain gamma = 0.1 and leakage sigma = 10 its output
# stays below 1e-3 N m against ~2 N m of disturbance; 'rbf-fast' is the network alone with
# gamma = 1000 and sigma = 0.1 (no DOB), 'full-fast' the same network beside the DOB.
# Variants (6): disturbance amplitude 1, 2 (paper), 3 N m x frequency 2 (paper), 6 rad/s.
description: "Helicopter ablation: RBF + DOB vs DOB only vs RBF only vs neither (+ a faster-adapting RBF), disturbance amplitude x frequency"
base: helicopter-ppc
controllers:
  - {name: full}
  - {name: no-rbf, scenario: helicopter-no-rbf}
  - {name: no-dob, scenario: helicopter-no-dob}
  - {name: neither, scenario: helicopter-backstepping}
  - {name: rbf-fast, set: [config.dob=null, "config.nn.gamma=[1000, 1000, 1000, 1000, 1000, 1000, 1000]", config.nn.sigma=0.1]}
  - {name: full-fast, set: ["config.nn.gamma=[1000, 1000, 1000, 1000, 1000, 1000, 1000]", config.nn.sigma=0.1]}
vary:
  - {name: amplitude_N_m, keys: [config.plant.disturbance_amplitude_N_m], values: [1.0, 2.0, 3.0]}
  - {name: frequency_rad_s, keys: [config.plant.disturbance_frequency_rad_s], values: [2.0, 6.0]}
seed_samples: false                # the helicopter loop has no random element
metrics: [envelope_margin_min_rad, "tracking_error_rms_last5s_rad[1]"]
success: {metric: inside_envelope}
