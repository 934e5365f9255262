# Paper 002: Elman and adaptive-RBF compensators, two-link arm.
paper: "002"
title: "Elman and adaptive-RBF compensators: two-link robot arm"
source: "Z. Yan, Y. Klochkov, L. Xi, Improving the Accuracy of a Robot by Using Neural Networks (open-access journal article)"
summary: "A two-link arm (MultibodyPlant) follows a sinusoidal reference under the disturbance d = 2 + 3e + 6de/dt with a controller model 60 % wrong; errors over the last 5 s of 20 s."
docs: [manipulator.md]
families: [manipulator]
runs:
  - {name: manipulator-rbf}
  - {name: manipulator-rbf-paper}
  - {name: manipulator-elman}
  - {name: manipulator-elman-paper}
  - {name: manipulator-nominal}
campaigns:
  - {name: manipulator-robustness, quick_samples: 6}
claims:
  - where: "Figs. 2-5"
    claim: "the adaptive RBF law (28)/(33) reaches the reference under the disturbance and the 60 % model error"
    paper: "reaches it (plots)"
    ours: "manipulator-rbf-paper:settle_time_s"
    baseline: "manipulator-nominal:settle_time_s"
    values: {status: "manipulator-rbf-paper:status", remedied: "manipulator-rbf:settle_time_s"}
    unit: "s to settle (errors < 0.01 rad for good)"
    rule: {reproduced: "ours < 15", partly: "remedied < 15"}
    why:
      reproduced: "the law as printed settles at {ours} s; the nominal controller never settles"
      partly: "the law as printed: {status}; with a reference prefilter (manipulator-rbf) it settles at {remedied} s; the nominal controller never settles"
      not_reproduced: "neither the printed law ({status}) nor the prefiltered one settles"
    docs: manipulator.md
  - where: "Figs. 6-9"
    claim: "the Elman compensator (14)/(15) reaches the reference"
    paper: "reaches it (plots)"
    ours: "manipulator-elman-paper:settle_time_s"
    baseline: "manipulator-nominal:settle_time_s"
    values: {rms: "manipulator-elman-paper:joint_rms_error_rad[0]", tuned: "manipulator-elman:settle_time_s"}
    unit: "s to settle (errors < 0.01 rad for good)"
    rule: {reproduced: "ours < 15", partly: "tuned < 15"}
    why:
      reproduced: "the printed gains settle at {ours} s"
      partly: "with the printed gain 20 it never settles (joint-1 rms {rms} rad); with gain 1000 (manipulator-elman) it settles at {tuned} s"
      not_reproduced: "it does not settle, printed gain or raised"
    docs: manipulator.md
  - where: "Sec. 5 (conclusion)"
    claim: "the RBF controller is faster, the Elman compensator more accurate"
    paper: "RBF faster, Elman more accurate"
    ours: "manipulator-rbf:settle_time_s"
    values: {elman_settle: "manipulator-elman:settle_time_s", rbf_rms: "manipulator-rbf:joint_rms_error_rad[0]", elman_rms: "manipulator-elman:joint_rms_error_rad[0]"}
    unit: s
    rule: {reproduced: "ours < elman_settle and elman_rms < rbf_rms", partly: "ours < elman_settle or elman_rms < rbf_rms"}
    why:
      reproduced: "RBF settles at {ours} s, Elman at {elman_settle} s; joint-1 rms Elman {elman_rms}, RBF {rbf_rms} rad"
      partly: "half of it: settle RBF {ours} s, Elman {elman_settle} s; joint-1 rms Elman {elman_rms}, RBF {rbf_rms} rad"
      not_reproduced: "neither half: settle RBF {ours} s, Elman {elman_settle} s; joint-1 rms Elman {elman_rms}, RBF {rbf_rms} rad"
    docs: manipulator.md
  - where: "Figs. 4, 8"
    claim: "the disturbance is cancelled after about 1 s"
    paper: "about 1 s"
    ours: "manipulator-rbf:disturbance_cancel_time_s"
    values: {elman: "manipulator-elman:disturbance_cancel_time_s"}
    unit: s
    rule: {reproduced: "ours <= 2 or elman <= 2", partly: "ours <= 5 or elman <= 5"}
    why:
      reproduced: "the model + disturbance residual stays below 1 N m from {ours} s (RBF) / {elman} s (Elman)"
      partly: "the residual stays below 1 N m only from {ours} s (RBF) / {elman} s (Elman)"
      not_reproduced: "the model + disturbance residual falls below 1 N m for good only at {ours} s (RBF) / {elman} s (Elman): the tracking is good, the cancellation is not"
    docs: manipulator.md
  - where: "beyond the paper"
    claim: "both laws hold over model errors 20-90 %, disturbances x0.5-3 and three initial states"
    paper: "(60 % and one disturbance only)"
    ours: "campaign/manipulator-robustness/rbf:success_rate"
    baseline: "campaign/manipulator-robustness/nominal:success_rate"
    values: {elman: "campaign/manipulator-robustness/elman:success_rate", n: "campaign/manipulator-robustness/rbf:n"}
    rule: {reproduced: "ours >= 0.9 and elman >= 0.9", partly: "ours >= 0.5 or elman >= 0.5"}
    why:
      reproduced: "settled within 15 s in {ours:.0%} (RBF) and {elman:.0%} (Elman) of {n} draws; nominal {baseline:.0%}"
      partly: "settled in {ours:.0%} (RBF) and {elman:.0%} (Elman) of {n} draws; nominal {baseline:.0%}"
      not_reproduced: "settled in {ours:.0%} (RBF) and {elman:.0%} (Elman) of {n} draws"
    docs: campaigns.md
figures:
  - !Overlay
    title: "joint-1 tracking error |q1 - q1_d|: RBF, Elman (gain 1000), Elman as printed, nominal baseline"
    runs: [manipulator-rbf, manipulator-elman, manipulator-elman-paper, manipulator-nominal]
    y: {logger: state, signal: q1, minus: q1_ref, minus_logger: reference, abs: true}
    ylabel: "|q1 - q1_d| [rad]"
    logy: true
    ylim: [1.0e-5, 1.0]
  - !Images
    title: "tracking error: RBF (left) and the nominal baseline (right)"
    runs: [manipulator-rbf, manipulator-nominal]
    file: tracking_error.png
  - !Images
    title: "torques: RBF (left) and Elman (right)"
    runs: [manipulator-rbf, manipulator-elman]
    file: torques.png
diagrams: [manipulator-rbf]
replays: [manipulator-rbf, manipulator-nominal]
