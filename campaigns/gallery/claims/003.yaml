# Paper 003: prescribed-performance backstepping + RBF + DOB, unmanned helicopter.
paper: "003"
title: "Prescribed-performance backstepping with an RBF network and a disturbance observer: helicopter attitude"
source: "R. Li et al., Mathematical Problems in Engineering, 2018 (open access)"
summary: "Helicopter attitude with an input time-delay term and a sinusoidal disturbance; the errors must stay inside the prescribed envelope rho(t). 10 s at 50 Hz."
docs: [helicopter.md]
families: [helicopter]
runs:
  - {name: helicopter-ppc}
  - {name: helicopter-no-rbf}
  - {name: helicopter-no-dob}
  - {name: helicopter-backstepping}
  - {name: helicopter-consistent}
  - {name: helicopter-ppc-30s, quick: false}
claims:
  - where: "Figs. 1-3"
    claim: "the tracking errors stay inside the prescribed envelope rho(t)"
    paper: "inside the envelope"
    ours: "helicopter-ppc:inside_envelope"
    baseline: "helicopter-backstepping:inside_envelope"
    values: {margin: "helicopter-ppc:envelope_margin_min_rad", base_margin: "helicopter-backstepping:envelope_margin_min_rad"}
    rule: {reproduced: "ours == true"}
    why:
      reproduced: "inside at every 5-ms plant sample, smallest margin {margin} rad (plain backstepping: {base_margin} rad)"
      not_reproduced: "leaves the envelope (smallest margin {margin} rad)"
    docs: helicopter.md
  - where: "Figs. 1-3, 30 s"
    claim: "the same over 30 s"
    paper: "inside the envelope"
    ours: "helicopter-ppc-30s:inside_envelope"
    values: {margin: "helicopter-ppc-30s:envelope_margin_min_rad"}
    rule: {reproduced: "ours == true"}
    why:
      reproduced: "inside for 30 s, smallest margin {margin} rad"
      not_reproduced: "leaves the envelope (smallest margin {margin} rad)"
    docs: helicopter.md
  - where: "Figs. 4-9"
    claim: "all closed-loop signals stay bounded"
    paper: "bounded"
    ours: "helicopter-ppc:status"
    values: {vc: "helicopter-ppc:v_c_max_abs", w: "helicopter-ppc:nn_weight_norm_max"}
    rule: {reproduced: "ours == 'ok'"}
    why:
      reproduced: "the run ends ok; max |v_c| = {vc} (a, b [rad], T_T [N]), network weight norm <= {w}"
      not_reproduced: "the run did not end ok ({ours})"
    docs: helicopter.md
  - where: "Sec. 3, RBF network"
    claim: "the RBF network compensates the unknown dynamics"
    paper: "part of the design"
    ours: "helicopter-ppc:tracking_error_rms_last5s_rad[1]"
    baseline: "helicopter-no-rbf:tracking_error_rms_last5s_rad[1]"
    values: {w: "helicopter-ppc:nn_weight_norm_max"}
    unit: "rad (theta, last 5 s)"
    rule: {reproduced: "ours <= 0.9 * baseline", partly: "ours <= 0.97 * baseline"}
    why:
      reproduced: "theta rms error {ours} rad with the network, {baseline} rad without it"
      partly: "a small gain: {ours} against {baseline} rad"
      not_reproduced: "theta rms error {ours} rad with the network, {baseline} rad without it (baseline = DOB only): with the printed gains its weights stay below {w}"
    docs: helicopter.md
  - where: "Sec. 3, DOB"
    claim: "the disturbance observer rejects the lumped disturbance"
    paper: "part of the design"
    ours: "helicopter-ppc:tracking_error_rms_last5s_rad[1]"
    baseline: "helicopter-no-dob:tracking_error_rms_last5s_rad[1]"
    unit: "rad (theta, last 5 s)"
    rule: {reproduced: "ours <= 0.5 * baseline", partly: "ours < baseline"}
    why:
      reproduced: "theta rms error {ours} rad with the DOB, {baseline} rad without it (baseline = RBF only)"
      partly: "a small gain: {ours} against {baseline} rad"
      not_reproduced: "no gain: {ours} against {baseline} rad"
    docs: helicopter.md
figures:
  - !Overlay
    title: "theta tracking error: full design, no RBF, no DOB, neither"
    runs: [helicopter-ppc, helicopter-no-rbf, helicopter-no-dob, helicopter-backstepping]
    y: {logger: state, signal: theta, minus: theta_r, minus_logger: reference}
    ylabel: "theta - theta_r [rad]"
    note: "the full design and the DOB-only loop lie on each other (the RBF output is tiny); no RBF and neither likewise"
  - !Images
    title: "errors and envelope: full design (left), plain backstepping (right)"
    runs: [helicopter-ppc, helicopter-backstepping]
    file: tracking_errors_envelope.png
  - !Images
    title: "disturbance observer estimate (full design)"
    runs: [helicopter-ppc]
    file: dob_estimate.png
diagrams: [helicopter-ppc]
