# The time-step audit at low rates (at 0.45 dt_spin, the reference). low-rate-study.yaml and
# low-rate-half.yaml differ only in time_step. The audit at 1 and 3 /s (study.yaml, half.yaml)
# measured the spin artefact where the study's frictional runs are fastest; 9 of the 13 rates
# of the 780 affected runs are lower. These cells take the two largest alpha at e 0.2, where
# dt_spin is 0.90 and 0.85 x 8.9e-6 s, at 0.03 and 0.1 /s, mu_p 1e-2 and 0.1, on (50,20) (the (100,40)
# cell of the audit at 1 /s was cut for the budget: 13 core-minutes at the half step). 20 s of shear (strain 0.6 and 2; a dislocation pass takes b/(H rate),
# 18 passes per unit strain at N_y 20), averaged over the second half: reduce with
# --window 0.5. Run both: scripts/spin-audit low-rate.

name: spin-audit-low-rate-half
store: spin-audit-low-rate-half.h5

material:                      # as in campaigns/paper.yaml
  density: 1000
  diameter: 1.0e-3
  youngs_modulus: 1.0e6
  poisson_ratio: 0.45

time_step:
  max: 8.9e-6
  policy: stable
  safety: 0.45                 # half of the stable policy's step (0.45 dt_spin)

protocol:
  relaxation_steps: 50000
  shear_steps: 2247191         # 20 s
  record_interval: 5000        # 449 records
  checkpoint_interval: 500000

grid:
  - sizes: [[50, 20]]
    alpha: [0.07, 0.09]
    shear_rate: [0.03, 0.1]
    friction: [1.0e-2, 0.1]
    restitution: [0.2]
