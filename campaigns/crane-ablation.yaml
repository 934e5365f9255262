# Ablation of the crane design (paper 004): which part earns its place.
# Controllers over the same draws, all with the same 2 ms controller and integrator step of
# `crane` (crane-baseline runs at 1 ms; here only the networks change): both RBF networks
# (saturation-error and disturbance), the saturation network alone (disturbance_network:
# null), the disturbance network alone (saturation_network: null), and none (both null:
# the sliding-mode law (12) alone; the actuators still clip at 15 N).
# Variants (6): the Coulomb friction force 1.5, 3 (the paper), 4.5 N on every axis x the
# step targets (1, 0.5, 1.5) m (Figs. 3-6) or (1, 1, 3) m (Sec. 4 text).
description: "Crane ablation: both networks vs saturation net only vs disturbance net only vs none, friction 1.5-4.5 N x two target sets"
base: crane
set: [config.replay=null]           # no Meshcat replay per sample
controllers:
  - {name: both}
  - {name: saturation-only, set: [config.disturbance_network=null]}
  - {name: disturbance-only, set: [config.saturation_network=null]}
  - {name: none, set: [config.saturation_network=null, config.disturbance_network=null]}
vary:
  - {name: friction_N, keys: [config.friction.force_N], values: [1.5, 3.0, 4.5]}
  - {name: target_m, keys: [config.reference.target_m], choices: ["[1.0, 0.5, 1.5]", "[1.0, 1.0, 3.0]"]}
seed_samples: false                # the crane loop has no random element
metrics: ["final_error_m[0]", "final_error_m[2]", "swing_max_deg[0]", "final_error_m[1]"]
success: {metric: targets_reached}
