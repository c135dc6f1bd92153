# Engine tests (tests/engine/): 2 relaxations and 8 shear runs of a small crystal, with and
# without friction, a few seconds on one core. Long enough to be killed or signalled while
# runs are in flight, short enough to be run many times. Every run is checkpointed several
# times (checkpoint_interval) so that a resume starts from the middle of a run.
name: engine_small
store: engine_small.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 10000
  shear_steps: 40000
  record_interval: 500
  checkpoint_interval: 5000

grid:
  sizes: [[16, 8]]
  alpha: [0.05]
  shear_rate: [1, 3]
  friction: [0, 0.1]
  restitution: [0.4, 0.8]
