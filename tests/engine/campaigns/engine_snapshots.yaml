# Engine snapshot test (campaign_snapshot_resume_test.sh): engine_long.yaml with snapshots every
# 30000 of the 300000 shear steps (10 per run), so that an interruption falls between snapshots
# taken before and after it.
name: engine_snapshots
store: engine_snapshots.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 10000
  shear_steps: 300000
  record_interval: 2000
  checkpoint_interval: 20000
  snapshot_interval: 30000

grid:
  sizes: [[24, 8]]
  alpha: [0.05]
  shear_rate: [1, 3]
  friction: [0, 0.1]
  restitution: [0.4]
