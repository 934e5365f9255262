# Paper 000 (ABNC), Sec. II.E, Figs. 2-3: linear short-period model, alpha pulse
# commands, left elevator hardover to -10 deg at 300 s.  The code defaults are the
# paper's design: the proportional ABNC with the Table 2 pitch gains, the pulse train,
# the actuators and the failure (docs/abnc.md, readings); only the run is set here.
diagram: short_period_abnc
description: "ABNC, linear short-period model, left elevator hardover -10 deg at 300 s (paper 000 Fig. 3)"
duration_s: 500.0                 # the paper's Fig. 3 time axis
# RK3 with error control, steps of at most one controller period (50 Hz)
integrator: {max_step_size: 0.02}
check_interval_s: 5.0             # the alpha envelope check every 5 s (a 500 s run)
