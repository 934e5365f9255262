#!/bin/bash
# Robustness of the calm-air pass (docs/landing.md): initial offsets, failure times.
# Usage: bash benchmarks/landing_robustness.sh > table.md  (about 20 runs, sequential)
cd "$(dirname "$0")/.."
T="nice .venv/bin/python benchmarks/landing_table.py"
C=(--set config.wind.turbulence.enabled=false --set "config.wind.east_steps_mps=[]" --set "config.wind.down_steps_mps=[]")
EA() { echo "config.failures=[{surface: 0, time_s: $1, mode: hardover, position_deg: -8.0}, {surface: 2, time_s: $2, mode: hardover, position_deg: 8.0}]"; }
AA() { echo "config.failures=[{surface: 2, time_s: $1, mode: hardover, position_deg: 8.0}, {surface: 3, time_s: $1, mode: hardover, position_deg: -10.0}]"; }
$T landing-calm --seeds 0
for o in "30.0, 0.0" "-30.0, 0.0" "0.0, 20.0" "0.0, -20.0"; do $T landing-calm --set "config.initial_offset_m=[$o]" --tag "offset [$o] m" --seeds 0 | tail -1; done
for tt in "10 8" "8 10" "5 5" "20 20" "50 50" "100 100" "150 150"; do set -- $tt; $T landing-ssrc-el-ail "${C[@]}" --set "$(EA $1 $2)" --tag "calm, t_f el $1 s, ail $2 s" --seeds 0 | tail -1; done
for tt in "10 8" "20 20" "100 100"; do set -- $tt; $T landing-msrc-el-ail "${C[@]}" --set "$(EA $1 $2)" --tag "calm, t_f el $1 s, ail $2 s" --seeds 0 | tail -1; done
for tt in "8" "20" "100"; do $T landing-msrc-ail-ail "${C[@]}" --set "$(AA $tt)" --tag "calm, t_f $tt s" --seeds 0 | tail -1; done
$T landing-ssrc-ail-ail landing-msrc-ail-ail-k017 --seeds 0 | tail -2
