# The study's low-rate claims on its protocol (as campaigns/paper-slice.yaml: 1e6 relaxation
# steps, 100 s of shear, a record every 10000 steps, final 20%, adaptive stopping at 5%):
#   grid[0]  the plateau at (400,40): 0.01 /s (strain 1: the run takes its full 100 s) and
#            0.025 /s (meets (100,40) at 0.1 /s in v_d/v_s; strain 1 after 40 s); with
#            campaigns/paper-sizes.yaml's (400,40) runs at 0.075 ... 0.25 /s;
#   grid[1]  the friction slope c at low rate: (100,40) at 0.01 /s, mu_p 1e-4, 1e-3, 1e-2 and
#            0.1 (mu_p 0 is the slice's run: five points for the line).
# Cut to fit the budget of the session that ran it (`orowan plan` prints the expected cost):
# (400,40) at 0.003 /s (a 100 s run of 16821 particles, ~40 core-minutes: the plateau is read
# from 0.01 and 0.025 /s, with the runs of campaigns/paper-sizes.yaml). scripts/reproduce sizes
# reruns it (resumable).

name: paper-low-rate
store: paper-low-rate.h5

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
  - sizes: [[400, 40]]
    alpha: [0.05]
    shear_rate: [0.01, 0.025]
    friction: [0]
    restitution: [0.4]
  - sizes: [[100, 40]]
    alpha: [0.05]
    shear_rate: [0.01]
    friction: [1.0e-4, 1.0e-3, 1.0e-2, 0.1]
    restitution: [0.4]
