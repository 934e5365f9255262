# ABNC+ SSRC in calm air (no turbulence, no shear steps); the failure cases in calm air are
# this file with config.failures set (docs/landing.md, "ABNC+ in calm air").
diagram: landing
base: landing-plus-ssrc-nominal
description: "ABNC+ SSRC landing in calm air"
config:
  wind: {turbulence: {enabled: false}, east_steps_mps: [], down_steps_mps: []}
