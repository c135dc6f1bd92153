# Same name and grid as engine_small.yaml but another material: a store of engine_small must
# refuse it.
name: engine_small
store: engine_small.h5

material:
  density: 2500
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
