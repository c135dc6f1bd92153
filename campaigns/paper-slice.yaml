# The study's own protocol on the part of its grid that a 2-core machine can afford: the
# (100,40) crystal (4221 particles), relaxed for 1e6 steps and sheared for 11235956 steps of
# 8.9e-6 s (100 s), a record every 10000 steps, steady values over the final 20% of each series.
# docs/reproduction.md is the report built from it (scripts/reproduce reruns everything).
#
# Adaptive stopping makes it affordable: a run stops at a check once its strain is past 1, its
# final-20% window (the study's) holds >= 32 records and is steady, and mu_b is known to 5%.
# A window of 32 records needs 160 records = 14.2 s of shear, so no run takes less than 14% of
# its full length; runs at rates <= 0.01 /s (strain <= 1) always run their full 100 s.
#
# The grid is a union of four products (docs/campaigns.md, `grid:` as a list):
#   grid[0]  the rate sweep of the frictionless crystal at e 0.4, all four alpha: the collapse
#   grid[1]  the low-rate end (plateau) at alpha 0.05
#   grid[2]  damping: e 0.2, 0.6, 0.8 at alpha 0.05, mu_p 0, through the linear regime
#   grid[3]  friction: mu_p 1e-3 ... 0.3 at alpha 0.05, e 0.4, rate 0.1 /s (v_d/v_s = 0.023)
# Cut to fit about 2.5 core-hours of expected cost (the study's 13 rates x 4 alpha alone are
# 52 runs whose lowest rates run full length, ~10 core-minutes each): 5 rates per alpha
# (0.003 and 0.03 only at alpha 0.05), two damping rates, mu_p 1e-4 left out (its effect,
# 2.8e-4 on mu_b, is below the plateau's scatter at this size).
# `orowan plan campaigns/paper-slice.yaml` prints the expected cost and the launch line.

name: paper-slice
store: paper-slice.h5

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s], the study's (below every bound on this grid)

protocol:
  relaxation_steps: 1000000
  shear_steps: 11235956        # 100 s
  record_interval: 10000
  checkpoint_interval: 500000
  adaptive_stop:
    target_relative_error: 0.05
    min_strain: 1.0
    check_interval: 100000     # every 10 records (0.89 s)
    window_fraction: 0.2       # the study's final 20%

grid:
  - sizes: [[100, 40]]
    alpha: [0.03, 0.05, 0.07, 0.09]
    shear_rate: [0.01, 0.1, 0.3, 1, 3]
    friction: [0]
    restitution: [0.4]
  - sizes: [[100, 40]]
    alpha: [0.05]
    shear_rate: [0.003, 0.03]
    friction: [0]
    restitution: [0.4]
  - sizes: [[100, 40]]
    alpha: [0.05]
    shear_rate: [0.1, 1]
    friction: [0]
    restitution: [0.2, 0.6, 0.8]
  - sizes: [[100, 40]]
    alpha: [0.05]
    shear_rate: [0.1]
    friction: [1.0e-3, 1.0e-2, 0.1, 0.3]
    restitution: [0.4]
