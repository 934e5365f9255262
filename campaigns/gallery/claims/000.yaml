# Paper 000: ABNC (Pashilkar, Sundararajan, Saratchandran, JGCD 2007).
# The claims as the paper states them; the numbers come from the runs named.
paper: "000"
title: "ABNC: adaptive backstepping with growing RBF networks (short-period demo, F-16 landing)"
source: "A. A. Pashilkar, N. Sundararajan, P. Saratchandran, Journal of Guidance, Control, and Dynamics, 2007"
summary: "A linear short-period demo with an elevator hardover (Fig. 3), then an F-16-class landing under surface failures judged by the Table 1 pill box (Figs. 4-8)."
docs: [abnc.md, landing.md, f16.md]
families: [short_period_abnc, landing]
runs:
  - {name: short-period}
  - {name: short-period-integral}
  - {name: short-period-ndi}
  - {name: landing-calm}
  - {name: landing-ndi-calm, quick: false}
  - {name: landing-ssrc-nominal, quick: false}
  - {name: landing-ndi-nominal, quick: false}
  - {name: landing-ssrc-el-ail}
  - {name: landing-ndi-el-ail, quick: false}
  - {name: landing-msrc-nominal, quick: false}
  - {name: landing-msrc-el-ail, quick: false}
  - {name: landing-msrc-ail-ail, quick: false}
  - {name: landing-ndi-msrc-ail-ail, quick: false}
  - {name: landing-ssrc-ail-ail}
campaigns:
  - {name: short-period-envelope, quick_samples: 6}
  # 336 draws x 3 controllers in the file; the seed is its outermost grid entry, so the first
  # 252 samples are every cell at turbulence seeds 0 and 1 (about 2300 s of CPU)
  - {name: landing-wind-envelope, samples: 252, quick_samples: 0}
claims:
  - where: "Fig. 3a, 100-300 s"
    claim: "alpha tracks the periodic pulse commands before the failure"
    paper: "tracks (plot only, no number)"
    ours: "short-period:alpha_nrmse_pre_failure"
    baseline: "short-period-ndi:alpha_nrmse_pre_failure"
    unit: "(rms error / rms command)"
    rule: {reproduced: "ours <= 0.3", partly: "ours <= 0.6"}
    why:
      reproduced: "rms tracking error {ours} of the command's; the exact linear inverse of this perfectly known model gets {baseline}"
      partly: "tracks loosely: rms error {ours} of the command's"
      not_reproduced: "rms error {ours} of the command's: it does not track"
    docs: abnc.md
  - where: "Fig. 3a, 300-500 s"
    claim: "after the left elevator hardover (-10 deg at 300 s) the loop stays stable, with a steady bias"
    paper: "stable, biased (plot only)"
    ours: "short-period:alpha_nrmse_post_failure"
    baseline: "short-period-ndi:alpha_nrmse_post_failure"
    values: {status: "short-period:status", amax: "short-period:alpha_max_abs_deg", pre: "short-period:alpha_nrmse_pre_failure"}
    rule: {reproduced: "status == 'ok' and amax < 10 and ours > pre", partly: "status == 'ok'"}
    why:
      reproduced: "bounded (max |alpha| {amax} deg) and biased: the normalised error rises from {pre} to {ours}; the NDI, which keeps the healthy model, gets {baseline}"
      partly: "the run stays stable but the bias the paper shows is not there ({pre} before, {ours} after)"
      not_reproduced: "the run does not stay stable ({status})"
    docs: abnc.md
  - where: "Sec. II.E, end"
    claim: "an integral error term in the full controller removes the steady error after the failure"
    paper: "integral term added (no formula, no number)"
    ours: "short-period-integral:alpha_nrmse_post_failure"
    baseline: "short-period:alpha_nrmse_post_failure"
    rule: {reproduced: "ours <= 0.5 * baseline", partly: "ours < baseline"}
    why:
      reproduced: "with the integral term (our k_I reading) the post-failure error is {ours} against {baseline} without it"
      partly: "the integral term lowers the post-failure error only a little: {ours} against {baseline}"
      not_reproduced: "the integral term does not lower the post-failure error: {ours} against {baseline}"
    docs: abnc.md
  - where: "Table 1, calm air (project check)"
    claim: "the ABNC cascade lands inside the pill box (no wind, no failure)"
    paper: "pill box: x 100-300 m, |y| < 5 m, sink < 1 m/s, ..."
    ours: "landing-calm:pill_box.pass"
    baseline: "landing-ndi-calm:pill_box.pass"
    values: {x: "landing-calm:touchdown.x_m", sink: "landing-calm:touchdown.sink_rate_mps"}
    rule: {reproduced: "ours == true"}
    why:
      reproduced: "touchdown at x = {x} m, sink rate {sink} m/s, inside every limit"
      not_reproduced: "outside the pill box in calm air (x = {x} m, sink {sink} m/s)"
    docs: landing.md
  - where: "Fig. 6, normal case"
    claim: "SSRC lands inside the pill box in the spec's turbulence and shears"
    paper: "inside the pill box"
    ours: "landing-ssrc-nominal:pill_box.pass"
    baseline: "landing-ndi-nominal:pill_box.pass"
    values: {worst: "landing-ssrc-nominal:pill_box.worst", calm: "landing-calm:pill_box.pass"}
    rule: {reproduced: "ours == true", partly: "calm == true"}
    why:
      reproduced: "inside the pill box in wind"
      partly: "outside the box in the spec's winds (worst limit: {worst}); inside in calm air (landing-calm)"
      not_reproduced: "outside the box in wind (worst limit: {worst}) and in calm air"
    docs: landing.md
  - where: "Fig. 6, failures"
    claim: "SSRC with the left elevator (-8 deg at 10 s) and left aileron (+8 deg at 8 s) failed lands inside the pill box, in wind"
    paper: "inside the pill box"
    ours: "landing-ssrc-el-ail:pill_box.pass"
    baseline: "landing-ndi-el-ail:pill_box.pass"
    values: {status: "landing-ssrc-el-ail:status", worst: "landing-ssrc-el-ail:pill_box.worst"}
    rule: {reproduced: "ours == true", partly: "status == 'ok'"}
    why:
      reproduced: "inside the pill box with both failures in wind"
      partly: "flies the whole path to touchdown with both failures, but lands outside the box in wind (worst limit: {worst})"
      not_reproduced: "does not reach touchdown ({status})"
    docs: landing.md
  - where: "Fig. 7, normal case"
    claim: "MSRC lands inside the pill box in wind"
    paper: "inside the pill box"
    ours: "landing-msrc-nominal:pill_box.pass"
    values: {status: "landing-msrc-nominal:status", worst: "landing-msrc-nominal:pill_box.worst"}
    rule: {reproduced: "ours == true", partly: "status == 'ok'"}
    why:
      reproduced: "inside the pill box in wind"
      partly: "reaches touchdown but outside the box (worst limit: {worst})"
      not_reproduced: "does not reach touchdown ({status})"
    docs: landing.md
  - where: "Fig. 7, failures"
    claim: "MSRC with the Fig. 6 failure pair lands inside the pill box in wind"
    paper: "inside the pill box"
    ours: "landing-msrc-el-ail:pill_box.pass"
    values: {status: "landing-msrc-el-ail:status", worst: "landing-msrc-el-ail:pill_box.worst"}
    rule: {reproduced: "ours == true", partly: "status == 'ok'"}
    why:
      reproduced: "inside the pill box in wind"
      partly: "reaches touchdown but outside the box (worst limit: {worst})"
      not_reproduced: "does not reach touchdown ({status})"
    docs: landing.md
  - where: "Fig. 8"
    claim: "MSRC with both ailerons stuck (+8 / -10 deg at 8 s) lands inside the pill box"
    paper: "inside the pill box"
    ours: "landing-msrc-ail-ail:pill_box.pass"
    baseline: "landing-ndi-msrc-ail-ail:pill_box.pass"
    values: {status: "landing-msrc-ail-ail:status", base_status: "landing-ndi-msrc-ail-ail:status", worst: "landing-msrc-ail-ail:pill_box.worst"}
    rule: {reproduced: "ours == true", partly: "status == 'ok'"}
    why:
      reproduced: "inside the pill box with both ailerons stuck; the NDI baseline: {base_status}"
      partly: "flies the whole path with both ailerons stuck but lands outside the box (worst limit: {worst}); the NDI baseline: {base_status}"
      not_reproduced: "does not reach touchdown ({status})"
    docs: landing.md
  - where: "Sec. II.F"
    claim: "negative control: SSRC cannot fly with both ailerons failed"
    paper: "loses control"
    ours: "landing-ssrc-ail-ail:status"
    values: {t: "landing-ssrc-ail-ail:sim_time_s"}
    rule: {reproduced: "ours == 'diverged'"}
    why:
      reproduced: "diverges at t = {t} s, as the paper says"
      not_reproduced: "the run does not diverge ({ours}), unlike the paper's statement"
    docs: landing.md
figures:
  - !Overlay
    title: "Fig. 3a: alpha of the ABNC, the ABNC + integral term and the NDI baseline"
    runs: [short-period, short-period-integral, short-period-ndi]
    y: {logger: aircraft, signal: alpha, scale: 57.29577951308232}
    reference: {logger: alpha_command, signal: alpha_d, scale: 57.29577951308232}
    ylabel: "alpha [deg]"
    note: "the left elevator goes hardover to -10 deg at 300 s"
  - !Overlay
    title: "Fig. 3a, zoom on the failure (260-420 s)"
    runs: [short-period, short-period-integral, short-period-ndi]
    y: {logger: aircraft, signal: alpha, scale: 57.29577951308232}
    reference: {logger: alpha_command, signal: alpha_d, scale: 57.29577951308232}
    ylabel: "alpha [deg]"
    xlim: [260, 420]
  - !Images
    title: "Fig. 3a as each run draws it: ABNC (left), NDI baseline (right)"
    runs: [short-period, short-period-ndi]
    file: fig3a_alpha_elevators.png
  - !Overlay
    title: "Landing: height over the ground track, calm air and wind"
    runs: [landing-calm, landing-ndi-calm, landing-ssrc-nominal, landing-ssrc-el-ail]
    x: {logger: state, signal: north}
    y: {logger: state, signal: h}
    xlabel: "north [m]"
    ylabel: "h [m]"
  - !Images
    title: "Fig. 4: ground track and profile, ABNC (left) and NDI (right), calm air"
    runs: [landing-calm, landing-ndi-calm]
    file: fig4_ground_track_profile.png
  - !Images
    title: "Fig. 6: states with the elevator and aileron failures in wind, ABNC SSRC (left) and NDI (right)"
    runs: [landing-ssrc-el-ail, landing-ndi-el-ail]
    file: fig6a_states.png
diagrams: [short-period, landing-calm]
