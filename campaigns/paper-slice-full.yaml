# Three runs of campaigns/paper-slice.yaml at their full length (no adaptive stopping), to show
# that the adaptive mu_b equals the full-length one within its error. An adaptive run's series
# is the first part of its full-length run's series bit for bit (stopping changes nothing before
# the stop), so the stop of each adaptive run can be located in these series too.

name: paper-slice-full
store: paper-slice-full.h5

material:
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step: 8.9e-6

protocol:
  relaxation_steps: 1000000
  shear_steps: 11235956
  record_interval: 10000
  checkpoint_interval: 500000

grid:
  sizes: [[100, 40]]
  alpha: [0.05]
  shear_rate: [0.1, 1, 3]
  friction: [0]
  restitution: [0.4]
