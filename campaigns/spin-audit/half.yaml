# The time-step audit of the study's e = 0.2 frictional runs (at half the stable policy's step (0.45 dt_spin)).
# docs/time-step-audit.md is its report; the three files differ only in time_step:
#   study.yaml (8.9e-6 s, fixed), stable.yaml (policy stable, 0.9 dt_spin), half.yaml (0.45).
# At e = 0.2 the spin bound of stick contacts dt_spin (kernel/stability.hpp) is 0.98, 0.90 and
# 0.85 x 8.9e-6 s at alpha 0.05, 0.07, 0.09: every frictional run of the study at e = 0.2
# with alpha >= 0.05 is above it. Cells: (50,20) for alpha 0.05, 0.07, 0.09, mu_p 1e-3 ... 0.3,
# rates 1 and 3 /s; one (100,40) cell (alpha 0.09, mu_p 0.3, rate 1 /s) shows that the effect
# is not a small-system one. 2e5 steps of 8.9e-6 s = 1.78 s of shear (strain 1.78 and 5.3),
# averaged over the second half: reduce with --window 0.5.
# Run all three: scripts/spin-audit (about 20 core-minutes).

name: spin-audit-half
store: spin-audit-half.h5

material:                      # as in campaigns/paper.yaml
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step:
  max: 8.9e-6
  policy: stable
  safety: 0.45                 # half of the stable policy's step

protocol:
  relaxation_steps: 50000
  shear_steps: 200000
  record_interval: 1000        # 200 records
  checkpoint_interval: 100000

grid:
  - sizes: [[50, 20]]
    alpha: [0.05, 0.07, 0.09]
    shear_rate: [1, 3]
    friction: [1.0e-3, 1.0e-2, 0.1, 0.3]
    restitution: [0.2]
  - sizes: [[100, 40]]
    alpha: [0.09]
    shear_rate: [1]
    friction: [0.3]
    restitution: [0.2]
