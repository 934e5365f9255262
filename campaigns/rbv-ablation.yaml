# Ablation of the booster design (paper 001): which part earns its place.
# Controllers over the same draws: the full design (SHL network + robust term, rbv-plus30),
# the network alone (robust_term: null), the robust term alone (the network frozen at its
# start weights, shl.adapt: false: W(0) = 0, so v_ad = 0, while its hidden layer still gives
# the robust term its s*), and the NDI baseline (!Ndi: no network, no robust term).
# The stated search for a condition where the robust term earns its place (issue 17,
# section 2): a slower network, adaptation gains Gamma_W 20 -> 1 and Gamma_V 10 -> 0.5
# ('slow-full' with the robust term, 'slow-nn-only' without it).
# Variants (5): the aerodynamic moment error the controller does not know, the plant's
# Cl, Cm, Cn times k from t = 0, k = 0.7, 0.85, 1.15, 1.3 (the paper's +30 %), 1.45.
description: "Booster ablation: NN + robust term vs NN only vs robust term only vs NDI (+ a slower network with and without the robust term), moment error -30 % .. +45 %"
base: rbv-plus30
controllers:
  - {name: full}
  - {name: nn-only, set: [config.controller.robust_term=null]}
  - {name: robust-only, set: [config.controller.shl.adapt=false]}
  - {name: ndi, scenario: rbv-plus30-ndi}
  - {name: slow-full, set: [config.controller.shl.gamma_W=1, config.controller.shl.gamma_V=0.5]}
  - {name: slow-nn-only, set: [config.controller.robust_term=null, config.controller.shl.gamma_W=1, config.controller.shl.gamma_V=0.5]}
vary:
  - name: moment_scale
    keys: ["config.plant.perturbation.scale[0]", "config.plant.perturbation.scale[1]", "config.plant.perturbation.scale[2]"]
    values: [0.7, 0.85, 1.15, 1.3, 1.45]
seed_samples: false                # the booster loop has no random element (V(0) has its own fixed seed)
metrics: [alpha_error_rms_deg, bank_error_rms_deg, alpha_error_max_deg]
