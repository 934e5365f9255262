# Debug case: the SSRC nominal landing without turbulence or shear steps.
diagram: landing
base: landing-ssrc-nominal
description: "ABNC SSRC landing in calm air (debug; flare calibration case)"
config:
  wind: {turbulence: {enabled: false}, east_steps_mps: [], down_steps_mps: []}
