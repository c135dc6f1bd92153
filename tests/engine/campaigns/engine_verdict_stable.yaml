# The validity verdict through a whole campaign (campaign_time_step_verdict_test.sh): (50,20),
# alpha 0.09, mu_p 0.3, rate 1 /s at e 0.2 and 0.6, with the time step stable.
name: engine_verdict_stable
store: engine_verdict_stable.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step:
  max: 8.9e-6
  policy: stable               # e 0.2: dt = 0.9 dt_spin; e 0.6: 8.9e-6 s
  safety: 0.9

protocol:
  relaxation_steps: 30000
  shear_steps: 120000
  record_interval: 400
  checkpoint_interval: 30000

grid:
  sizes: [[50, 20]]
  alpha: [0.09]
  shear_rate: [1]
  friction: [0.3]
  restitution: [0.2, 0.6]
