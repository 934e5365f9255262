# Paper 004: adaptive HJI sliding mode + two RBF networks, 3-D overhead crane.
paper: "004"
title: "Adaptive HJI sliding mode with two RBF networks: 3-D overhead crane"
source: "Adaptive HJI Sliding Mode Control of Three Dimensional Overhead Cranes (the project's copy prints neither authors nor venue)"
summary: "Trolley, bridge and rope length to step targets with the total actuator force limited to 15 N; 20 s per run."
docs: [crane.md]
families: [crane]
runs:
  - {name: crane}
  - {name: crane-baseline}
  - {name: crane-smooth}
  - {name: crane-far, quick: false}
  - {name: crane-far-baseline, quick: false}
  - {name: crane-position-friction, quick: false}
claims:
  - where: "Figs. 3-4"
    claim: "trolley, bridge and rope length reach the targets (1.0, 0.5, 1.5) m"
    paper: "reached"
    ours: "crane:targets_reached"
    baseline: "crane-baseline:targets_reached"
    values: {err: "crane:final_error_m", base_err: "crane-baseline:final_error_m"}
    rule: {reproduced: "ours == true"}
    why:
      reproduced: "final errors x, y, l = {err} m; without the networks {base_err} m"
      not_reproduced: "final errors {err} m"
    docs: crane.md
  - where: "Sec. 4 text"
    claim: "the far targets (1, 1, 3) m are reached too"
    paper: "reached"
    ours: "crane-far:targets_reached"
    baseline: "crane-far-baseline:targets_reached"
    values: {err: "crane-far:final_error_m"}
    rule: {reproduced: "ours == true"}
    why:
      reproduced: "final errors {err} m"
      not_reproduced: "final errors {err} m"
    docs: crane.md
  - where: "Fig. 5"
    claim: "the swing stays below 2 deg"
    paper: "< 2 deg"
    ours: "crane:swing_max_deg"
    baseline: "crane-baseline:swing_max_deg"
    values: {smooth: "crane-smooth:swing_max_deg"}
    unit: "deg (phi, theta)"
    rule: {reproduced: "max(ours) < 2", partly: "max(smooth) < 2"}
    why:
      reproduced: "peak swing {ours} deg"
      partly: "with the step targets and the 15 N limit the peak swing is {ours} deg; with a minimum-jerk reference (crane-smooth) {smooth} deg"
      not_reproduced: "peak swing {ours} deg, {smooth} deg with the smooth reference"
    docs: crane.md
  - where: "Fig. 5"
    claim: "the swing is removed at rest"
    paper: "removed"
    ours: "crane:swing_residual_deg"
    baseline: "crane-baseline:swing_residual_deg"
    unit: "deg, last 2 s"
    rule: {reproduced: "max(ours) < 0.1", partly: "max(ours) < 0.5"}
    why:
      reproduced: "residual swing {ours} deg over the last 2 s; without the networks {baseline} deg"
      partly: "a residual swing of {ours} deg remains"
      not_reproduced: "a residual swing of {ours} deg remains"
    docs: crane.md
  - where: "Fig. 6"
    claim: "the control force stays within |u| <= 15 N"
    paper: "<= 15 N"
    ours: "crane:u_command_max_abs_N"
    values: {applied: "crane:u_applied_max_abs_N"}
    unit: "N (x, y, l)"
    rule: {reproduced: "max(ours) <= 15", partly: "max(applied) <= 15"}
    why:
      reproduced: "the controller's command stays within 15 N ({ours} N)"
      partly: "the controller asks for up to {ours} N; the actuator saturation applies at most {applied} N (the saturation network learns the difference)"
      not_reproduced: "the applied force exceeds 15 N ({applied} N)"
    docs: crane.md
  - where: "Sec. 3, networks"
    claim: "the two RBF networks compensate the saturation error and the disturbance (friction)"
    paper: "part of the design"
    ours: "crane:final_error_m"
    baseline: "crane-baseline:final_error_m"
    unit: "m (x, y, l)"
    rule: {reproduced: "max(ours) <= 0.1 * max(baseline)", partly: "max(ours) < max(baseline)"}
    why:
      reproduced: "the networks remove the baseline's friction stall: final error {ours} m against {baseline} m without them"
      partly: "a small gain: {ours} m against {baseline} m"
      not_reproduced: "no gain: {ours} m against {baseline} m"
    docs: crane.md
figures:
  - !Overlay
    title: "trolley position x: adaptive HJI + networks, no networks, smooth reference"
    runs: [crane, crane-baseline, crane-smooth]
    y: {logger: crane, signal: x}
    reference: {logger: reference, signal: x_d}
    ylabel: "x [m]"
  - !Overlay
    title: "swing angle phi"
    runs: [crane, crane-baseline, crane-smooth]
    y: {logger: crane, signal: phi, scale: 57.29577951308232}
    ylabel: "phi [deg]"
    note: "the paper's bound is 2 deg"
  - !Images
    title: "positions: with the networks (left), without (right)"
    runs: [crane, crane-baseline]
    file: positions.png
  - !Images
    title: "swing: step targets (left), minimum-jerk reference (right)"
    runs: [crane, crane-smooth]
    file: swing.png
diagrams: [crane]
replays: [crane, crane-baseline]
