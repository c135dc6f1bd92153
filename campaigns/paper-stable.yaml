# The study's full grid (campaigns/paper.yaml) with the stable time-step policy: every run at
# dt <= min(8.9e-6 s, 0.9 x its stability bounds). Only the frictional runs at e = 0.2 and
# alpha >= 0.05 (the 780 runs the study ran above the spin bound of stick contacts) take a
# smaller step, with their step counts scaled so that they cover the same 100 s and record at
# the same strains
# (docs/campaigns.md, "Time step policy"). `orowan plan campaigns/paper-stable.yaml` prints
# the dt of each group and the cost against the fixed step.

name: paper-stable
store: paper-stable.h5         # created in the working directory

material:                      # the spheres of the LAMMPS reference (reference/)
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step:
  max: 8.9e-6                  # [s], the study's step, which no run exceeds
  policy: stable
  safety: 0.9

protocol:
  relaxation_steps: 1000000    # 8.9 s at mu_p = 0: the dislocation forms and comes to rest
  shear_steps: 11235956        # 100 s of shear: ceil(100 s / dt)
  # 1123 records per shear run: 10 records per dislocation pass at the slowest rate
  # (0.003/s, a pass every ~9.4 s at N_y = 40) and a series of 8 doubles x 12 observables x
  # 4992 runs x 1123 records = 0.5 GB in the store.
  record_interval: 10000
  # Every 0.5e6 steps = 4.45 s of simulated time: a few minutes of computing in the largest
  # frictional run (16821 particles; `orowan plan --walltime` prints it), the most a crash
  # (not a time limit, which checkpoints at once) can lose.
  checkpoint_interval: 500000

grid:
  sizes: [[100, 40], [200, 40], [400, 40], [100, 80]]   # [N_x, N_y]
  alpha: [0.03, 0.05, 0.07, 0.09]                       # overlap of neighbours / d
  shear_rate: [0.003, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1, 2, 3]  # [1/s]
  friction: [0, 1.0e-4, 1.0e-3, 1.0e-2, 0.1, 0.3]       # mu_p
  restitution: [0.2, 0.4, 0.6, 0.8]                     # nominal e (LAMMPS tsuji damping)
