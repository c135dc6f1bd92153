# The study's full grid (campaigns/paper.yaml) at the largest step its bounds allow, capped at
# twice the study's: every run at dt <= min(1.78e-5 s, 0.9 x its stability bounds), with
# adaptive stopping at a 5% error of mu_b (as campaigns/paper-slice.yaml). Every run covers the
# same simulated times as the study's (8.9 s of relaxation, 100 s of shear, a record every
# 0.089 s), so the step counts below are those of dt = 1.78e-5 s; `policy: stable` scales them
# for the runs that take a smaller step (docs/campaigns.md, "Time step policy").
#
# Why 2 dt_0: the step measured accurate on the study's cells. mu_b at 2 dt_0 (frictionless)
# and at 0.9 of the spin bound (frictional, 0.75 ... 2.2 dt_0) against the same runs at
# 0.25 dt_0 stays within max(2 errors, 0.3%) with every validity measure passing, and 3 dt_0
# already biases frictionless mu_b by 0.2% (docs/performance.md, "A larger step where the bounds
# allow it"; bench/results/step-accuracy/). `orowan plan campaigns/paper-fast.yaml` prints the
# dt of each group and the expected cost; docs/time-step-audit.md compares it with the others.

name: paper-fast
store: paper-fast.h5           # created in the working directory

material:                      # the spheres of the LAMMPS reference (reference/)
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step:
  max: 1.78e-5                 # [s], twice the study's 8.9e-6 s; frictional runs at e < 0.8
  policy: stable               #   mostly take 0.9 x their spin bound, below it
  safety: 0.9

protocol:                      # step counts at dt = 1.78e-5 s (the same simulated times as
  relaxation_steps: 500000     #   paper-stable.yaml): 8.9 s, the dislocation forms and rests
  shear_steps: 5617978         # 100 s of shear: ceil(100 s / dt)
  record_interval: 5000        # 0.089 s: 1123 records per full-length run
  checkpoint_interval: 250000  # 4.45 s of simulated time, as paper-stable.yaml
  adaptive_stop:               # as campaigns/paper-slice.yaml
    target_relative_error: 0.05
    min_strain: 1.0
    check_interval: 50000      # every 10 records (0.89 s)
    window_fraction: 0.2       # the study's final 20%

grid:
  sizes: [[100, 40], [200, 40], [400, 40], [100, 80]]   # [N_x, N_y]
  alpha: [0.03, 0.05, 0.07, 0.09]                       # overlap of neighbours / d
  shear_rate: [0.003, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1, 2, 3]  # [1/s]
  friction: [0, 1.0e-4, 1.0e-3, 1.0e-2, 0.1, 0.3]       # mu_p
  restitution: [0.2, 0.4, 0.6, 0.8]                     # nominal e (LAMMPS tsuji damping)
