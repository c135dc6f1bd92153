# Engine fault tests (disk full, read-only, damaged checkpoints, lost workers): 1 relaxation and
# 2 shear runs of a small crystal, a few seconds each on one core, checkpointed every 5000
# steps, so that a fault meets runs in flight and a resume starts from the middle of a run.
name: engine_faults
store: engine_faults.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 5000
  shear_steps: 80000
  record_interval: 1000
  checkpoint_interval: 5000

grid:
  sizes: [[24, 8]]
  alpha: [0.05]
  shear_rate: [3]
  friction: [0, 0.1]
  restitution: [0.4]
