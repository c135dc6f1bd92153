# A campaign whose time step is within the stability bound for one alpha and far beyond it for
# the other (kernel/stability.hpp: dt_max = t_c / 5, t_c the Hertz contact time at the overlap
# alpha d, falls as alpha^(-1/4)). dt = 3.0e-5 s is 0.74 of the bound at alpha 0.01
# (4.06e-5 s) and 1.56 times the bound at alpha 0.2 (1.92e-5 s). Only
# `orowan run --allow-unstable-time-step` accepts it. Measured: the alpha 0.2 relaxation blows
# up within about 50 steps (particles leave the walls), its shear runs fail with it, and the
# alpha 0.01 relaxation and shear runs finish.
name: engine_blowup
store: engine_blowup.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 3.0e-5

protocol:
  relaxation_steps: 4000
  shear_steps: 8000
  record_interval: 100
  checkpoint_interval: 2000

grid:
  sizes: [[16, 8]]
  alpha: [0.01, 0.2]
  shear_rate: [1]
  friction: [0, 0.1]
  restitution: [0.4]
