# campaigns/paper-slice.yaml's 32 runs (the study's cells on (100,40)) with
# campaigns/paper-fast.yaml's time step and protocol: every run at dt <= min(1.25 dt_0, 0.9 x
# its bounds), the same simulated times, adaptive stopping at 5%. Compared run by run with the
# committed paper-slice table (dt_0) in bench/results/paper-fast-slice/.

name: paper-fast-slice
store: paper-fast-slice.h5

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step:
  max: 1.1125e-5               # [s], 1.25 x the study's 8.9e-6 s; frictional runs at e 0.2, and
  policy: stable               #   at e 0.4 for alpha >= 0.07, take 0.9 x their spin bound
  safety: 0.9

protocol:                      # step counts at dt = 1.1125e-5 s (the same simulated times as
  relaxation_steps: 800000     #   paper-stable.yaml): 8.9 s, the dislocation forms and rests
  shear_steps: 8988765         # 100 s of shear: ceil(100 s / dt)
  record_interval: 8000        # 0.089 s: 1123 records per full-length run
  checkpoint_interval: 400000  # 4.45 s of simulated time, as paper-stable.yaml
  adaptive_stop:               # as campaigns/paper-slice.yaml
    target_relative_error: 0.05
    min_strain: 1.0
    check_interval: 80000      # every 10 records (0.89 s)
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
