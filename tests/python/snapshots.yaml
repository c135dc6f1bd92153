# campaigns/tiny.yaml with snapshots, for the snapshot tests (tests/python/test_snapshots.py):
# every shear run keeps its configuration every 4000 of its 20000 steps, 5 snapshots, the last
# at the final step. Format: docs/campaigns.md.

name: tiny_snapshots
store: tiny_snapshots.h5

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
  snapshot_interval: 4000      # 5 snapshots per shear run, at steps 4000 ... 20000

grid:
  sizes: [[20, 8], [24, 8]]    # 205 and 245 particles
  alpha: [0.05]
  shear_rate: [1, 10]          # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
