# tests/cli/status_eta_test.sh: a campaign of some 15-40 s on one worker, frictional and
# frictionless runs (the cost model weighs them 2.5 : 1), checkpointed often enough that
# `orowan status` sees progress every second or two.
name: eta
store: eta.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 10000
  shear_steps: 120000
  record_interval: 1000
  checkpoint_interval: 12000

grid:
  sizes: [[40, 16]]            # 729 particles with the walls
  alpha: [0.05]
  shear_rate: [1, 2, 5]        # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
