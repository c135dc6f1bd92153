# The demonstration campaign that the README's main command runs:
#   mpirun -np 3 orowan run campaigns/demo.yaml      (2 cores; see `orowan plan`)
# 3 relaxations and 42 shear runs; with the cost model of engine/campaign/cost_model.hpp
# (4.5e7 particle-steps/s per core frictionless, 1.1e7 with friction) they cost about
# 11 core-minutes, i.e. about 6 minutes on 2 cores (`orowan plan campaigns/demo.yaml
# --cores 2` prints the current estimate). Format: docs/campaigns.md.
#
# How the grid keeps the physics of campaigns/paper.yaml at a fraction of its cost:
# - Size (50,20): the paper's smallest crystal (100,40) at half scale, 1111 particles.
#   H = sqrt(3) (N_y + 1) b / 2 = 18.2 b, L = 50 b.
# - The control parameter v_d / v_s (v_d = L H shear_rate / b, v_s = sqrt(E sqrt(alpha)/rho),
#   engine/campaign/dislocation_speeds.hpp) is, for this size,
#     alpha 0.03: 0.0670 shear_rate,  0.05: 0.0578 shear_rate,  0.07: 0.0520 shear_rate,
#   so the shear rates 0.2 ... 20 /s span v_d / v_s from 0.010-0.013 to 1.0-1.3, the paper's
#   range from slow glide to the sound barrier. (Smaller sizes would need faster walls to reach
#   v_d ~ v_s, and at alpha 0.09 the (50,20) crystal fails at 20 /s: overlaps pass 0.25 d.)
# - Passes: one pass of the dislocation takes b / (H shear_rate) = 1 / (18.2 shear_rate) s.
#   250000 steps of 8.9e-6 s = 2.225 s of shear are 8.1 passes at the slowest rate (0.2 /s)
#   and 810 at the fastest, so every shear run sees several passes and the steady average
#   (second half of the series) still holds about four.
# - Friction: mu_p = 0 (frictionless glide: almost no resistance at slow rates) and 0.1.
# - Relaxation: 50000 steps (0.45 s): at e = 0.4 the residual shear stress of this crystal
#   falls below 1e-6 of sigma_yy by 30000 steps.

name: demo
store: demo.h5                 # created in the working directory

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s], the paper's (0.43 of the bound at alpha 0.07)

protocol:
  relaxation_steps: 50000
  shear_steps: 250000
  record_interval: 500         # 500 records per shear run, 62 per pass at 0.2 /s
  checkpoint_interval: 50000   # 5 checkpoints per run (a few seconds of computing apart)

grid:
  sizes: [[50, 20], [100, 20]]
  alpha: [0.03, 0.05, 0.07]
  shear_rate: [0.2, 0.5, 1, 2, 5, 10, 20]   # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
