# Engine interruption tests (kill -9, signals): 1 relaxation and 4 long shear runs of a small
# crystal, each shear run a few seconds on one core and checkpointed every 20000 steps, so that
# a test can interrupt a run in flight with seconds to spare even on a loaded machine.
name: engine_long
store: engine_long.h5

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

grid:
  sizes: [[24, 8]]
  alpha: [0.05]
  shear_rate: [1, 3]
  friction: [0, 0.1]
  restitution: [0.4]
