# Adaptive stopping test (campaign_adaptive_stop_test.sh): 1 relaxation and 4 shear runs of a
# small crystal, each of which stops early (at 90000-170000 of its 300000 steps, about 0.5-2 s
# on one core), checkpointed every 20000 steps so that a kill hits a run before its stop.
# min_strain 1.5 is reached at step 168540 at 1 /s and 84270 at 2 /s (strain = rate step dt).
name: engine_adaptive
store: engine_adaptive.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 10000
  shear_steps: 300000
  record_interval: 1000
  checkpoint_interval: 20000
  adaptive_stop:
    target_relative_error: 0.05
    min_strain: 1.5
    check_interval: 10000
    window_fraction: 0.5

grid:
  sizes: [[24, 8]]
  alpha: [0.05]
  shear_rate: [1, 2]
  friction: [0, 0.1]
  restitution: [0.4]
