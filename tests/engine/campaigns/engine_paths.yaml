# Kernel-path tests (tests/engine/campaign_kernel_path_test.sh): 1 relaxation and 2 frictional
# shear runs of a small crystal, about a second on one core.
name: engine_paths
store: engine_paths.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 4000
  shear_steps: 6000
  record_interval: 500
  checkpoint_interval: 2000

grid:
  sizes: [[16, 8]]
  alpha: [0.05]
  shear_rate: [1, 3]
  friction: [0.1]
  restitution: [0.4]
