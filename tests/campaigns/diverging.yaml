# tests: an unstable short-period plant under NDI with tight elevator limits diverges;
# with wide limits it does not.  Sample 2 is made to raise by the test's worker function.
description: "tests: failure isolation (a diverging sample, an ok one, a raising one)"
base: short-period-ndi
set: ["config.plant.A=[[0.6485, 0.8883], [0.8122, 0.6491]]", duration_s=8, check_interval_s=1,
      "config.failures[0].time_s=1", "config.failures[0].position_deg=0.2",
      config.windows.settle_s=0.5, config.windows.recovery_s=0.5]
vary:
  - {name: limit_deg, keys: [config.actuator.position_max_deg, config.actuator.position_min_deg], scale: [1, -1], values: [0.2, 25, 30]}
metrics: [alpha_nrmse_post_failure]
envelope: []
