# Adaptive stopping measured (bench/adaptive_stopping.md): a grid like demo.yaml's,
# smaller and with 6x longer shear runs, whose shear runs stop once mu_b is known to 2%.
#   mpirun -np 3 orowan run campaigns/adaptive.yaml
# bench/adaptive_stopping.py writes the same campaign without `adaptive_stop` (fixed-length
# runs, its own store) and compares the two stores. 1 relaxation and 10 shear runs of the
# (50,20) crystal (1111 particles): at most about 8 core-minutes (`orowan plan`), every run
# at its full length. Format: docs/campaigns.md.
#
# - v_d / v_s = 0.0578 shear_rate at (50,20), alpha 0.05 (demo.yaml), so the rates 0.5 ... 10
#   span v_d / v_s from 0.03 to 0.58.
# - 1.5e6 steps of 8.9e-6 s = 13.35 s of shear: a strain of 6.7 at 0.5 /s (121 passes of the
#   dislocation, one per b / (H shear_rate) = 0.11 s) and of 134 at 10 /s.
# - Stopping: checked every 15000 steps (1% of a run) once the strain reaches 2 (30% of the
#   slowest run), on the second half of the series (window_fraction 0.5, as demo.yaml's
#   reduction), at a 2% relative standard error of mu_b.

name: adaptive
store: adaptive.h5

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s]

protocol:
  relaxation_steps: 50000
  shear_steps: 1500000
  record_interval: 1500        # 1000 records per full-length shear run
  checkpoint_interval: 150000
  adaptive_stop:
    target_relative_error: 0.02  # stop once error(mu_b) / |mu_b| <= 2%
    min_strain: 2.0              # never before a shear strain of 2
    check_interval: 15000        # steps between two checks (a multiple of record_interval)
    window_fraction: 0.5         # averaged: the final half (reduce with --window 0.5)

grid:
  sizes: [[50, 20]]
  alpha: [0.05]
  shear_rate: [0.5, 1, 2, 5, 10]   # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
