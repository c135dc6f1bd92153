# A tiny campaign for tests (the MPI, resume and Slurm tests run it many times): 2 relaxations
# and 8 shear runs, with and without friction, of crystals of ~200 particles. About 1
# core-second in all (`orowan plan campaigns/tiny.yaml`), so it finishes in seconds on 2
# cores; its checkpoint interval is a quarter of a shear run, so an interrupted run resumes
# from a checkpoint. It shows no physics worth reading: a pass of the dislocation takes
# 0.12 / shear_rate s here, and 20000 steps are 0.18 s.
# Format: docs/campaigns.md.

name: tiny
store: tiny.h5

material:
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s]

protocol:
  relaxation_steps: 5000
  shear_steps: 20000
  record_interval: 200         # 100 records per shear run
  checkpoint_interval: 5000    # 4 checkpoints per shear run, 1 per relaxation

grid:
  sizes: [[20, 8], [24, 8]]    # 205 and 245 particles
  alpha: [0.05]
  shear_rate: [1, 10]          # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
