# Ablation of the landing design (paper 000, Sec. III-IV): do the networks' neurons earn
# their place?  Controllers over the same draws: the ABNC as published (SSRC, growing RBF
# networks, n_max = 20; landing-ssrc-nominal, no failure) and bias-only networks
# (controller.growth.n_max = 0: each network is its bias weight, no neurons).
# Variants: calm air (W20 = 0, shear scale 0) and the wind envelope's 10 kt row (W20 = 10 kt
# with the POE row following W20, as in landing-wind-envelope; shear scale 1: the spec's
# shear steps), turbulence seeds 0-4 in each.  Calm air has no random element: its five
# seeds are the same run (a repeatability check).  The seed is the outermost grid entry, so
# that a campaign stopped early (--samples) has every cell at the same number of seeds.
description: "Landing ablation: ABNC vs bias-only networks, calm air and W20 = 10 kt (shear scale 1), seeds 0-4"
base: landing-ssrc-nominal
set: [config.wind.turbulence.poe=0]
controllers:
  - {name: abnc}
  - {name: bias-only, set: [config.controller.growth.n_max=0]}
vary:
  - {name: turbulence_seed, keys: [seed], values: [0, 1, 2, 3, 4]}
  - name: w20_kt
    keys: [config.wind.turbulence.w20_kt, config.wind.shear_scale]
    scale: [1.0, 0.1]
    values: [0.0, 10.0]
num_samples: 1
seed_samples: false                # the seed is a grid entry
metrics: [pill_box.x.value, pill_box.sink_rate.value, pill_box.x.margin, pill_box.sink_rate.margin, pill_box.worst]
success: {metric: pill_box.pass}
