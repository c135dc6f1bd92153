# The demonstration campaign that the README's main command runs:
#   mpirun -np 3 orowan run campaigns/demo.yaml      (2 cores; see `orowan plan`)
# 6 relaxations and 84 shear runs; with the cost model of engine/campaign/cost_model.hpp
# (8.0e7 particle-steps/s per core frictionless, 3.2e7 with friction) they cost about
# 13 core-minutes, i.e. about 6.5 minutes on 2 cores (`orowan plan campaigns/demo.yaml
# --cores 2` prints the current estimate; run one by one with the kernel they took 13.2
# core-minutes here). Format: docs/campaigns.md.
#
# How the grid keeps the physics of campaigns/paper.yaml at a fraction of its cost:
# - Sizes (50,20) and (100,20): the paper's (100,40) at half height, 1111 and 2211 particles.
#   Both have H = sqrt(3) (N_y + 1) b / 2 = 18.2 b, so the same shear rate drives the same
#   wall speed and the same number of passes, at v_d / v_s differing by 2: the two sizes
#   test that the stress depends on v_d / v_s rather than on the shear rate.
# - The control parameter v_d / v_s (v_d = L H shear_rate / b, v_s = sqrt(E sqrt(alpha)/rho),
#   engine/campaign/dislocation_speeds.hpp) is
#                   alpha 0.03         0.05               0.07
#     (50,20)       0.0670 rate        0.0578 rate        0.0520 rate
#     (100,20)      0.134 rate         0.116 rate         0.104 rate
#   so the shear rates 0.2 ... 20 /s span v_d / v_s from 0.010-0.027 to 1.0-2.7, the paper's
#   range from slow glide past the sound barrier. (A smaller N_x would need faster walls to
#   reach v_d ~ v_s; at alpha 0.09 the (50,20) crystal fails at 20 /s, overlaps pass 0.25 d.)
# - Passes: one pass of the dislocation takes b / (H shear_rate) = 1 / (18.2 shear_rate) s.
#   250000 steps of 8.9e-6 s = 2.225 s of shear are 8.1 passes at the slowest rate (0.2 /s)
#   and 810 at the fastest, so every shear run sees several passes and the steady average
#   (second half of the series) still holds about four.
# - Friction: mu_p = 0 (frictionless glide: almost no resistance at slow rates) and 0.1.
# - Relaxation: 50000 steps (0.45 s): at e = 0.4 the residual shear stress of both crystals
#   falls below 1e-6 of sigma_yy within 20000 steps (alpha 0.03 and 0.07 checked), and the
#   kinetic energy falls by over 10 orders of magnitude from step 5000 to step 50000.

name: demo
store: demo.h5                 # created in the working directory

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s], the paper's (0.36 of the bound at alpha 0.07)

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
