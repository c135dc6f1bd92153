# The study's full grid (campaigns/paper.yaml) at the largest step measured accurate on its
# cells: every run at dt <= min(1.1125e-5 s, 0.9 x its stability bounds), 1.25 x the study's
# 8.9e-6 s, with adaptive stopping at a 5% error of mu_b (as campaigns/paper-slice.yaml). Every
# run covers the same simulated times as the study's (8.9 s of relaxation, 100 s of shear, a
# record every 0.089 s), so the step counts below are those of dt = 1.1125e-5 s;
# `policy: stable` scales them for the runs that take a smaller step (docs/campaigns.md, "Time
# step policy").
#
# Why 1.25 dt_0: mu_b at each step against the same run at 0.25 dt_0 must agree within
# max(2 errors, 0.3%) with every validity measure passing (docs/performance.md, "A larger step
# where the bounds allow it"; bench/results/step-accuracy/). Frictionless runs pass at 2 dt_0
# and frictional (50,20) runs at 0.9 of their spin bound (up to 2.2 dt_0), but the (100,40)
# cell alpha 0.05, e 0.6, mu_p 0.1 at 3 /s is biased -0.20% at dt_0, -0.25% at 1.25 dt_0,
# -0.30% at 1.32 dt_0 and -0.48% at 1.69 dt_0: 1.25 dt_0 is the largest step measured that
# passes there. `orowan plan
# campaigns/paper-fast.yaml` prints the dt of each group and the expected cost.

name: paper-fast
store: paper-fast.h5           # created in the working directory

material:                      # the spheres of the LAMMPS reference (reference/)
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
  sizes: [[100, 40], [200, 40], [400, 40], [100, 80]]   # [N_x, N_y]
  alpha: [0.03, 0.05, 0.07, 0.09]                       # overlap of neighbours / d
  shear_rate: [0.003, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1, 2, 3]  # [1/s]
  friction: [0, 1.0e-4, 1.0e-3, 1.0e-2, 0.1, 0.3]       # mu_p
  restitution: [0.2, 0.4, 0.6, 0.8]                     # nominal e (LAMMPS tsuji damping)
