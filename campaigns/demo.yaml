# The demonstration campaign that the README's main command runs:
#   mpirun -np 3 orowan run campaigns/demo.yaml      (2 cores; see `orowan plan`)
# 6 relaxations and 48 shear runs that stop once their mu_b is known (adaptive stopping), so
# that scripts/demo ends within about 6 minutes on a fresh 2-core machine, build included.
# `orowan plan campaigns/demo.yaml --cores 2` prints the cost model's estimate (full length: an
# upper bound; the runs that stop early take a fraction of it). Format: docs/campaigns.md.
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
#   so the shear rates 0.25, 1, 5, 20 /s (a factor of 4-5 apart) span v_d / v_s from
#   0.013-0.034 to 1.0-2.7, the paper's range from slow glide past the sound barrier. (A
#   smaller N_x would need faster walls to reach v_d ~ v_s; at alpha 0.09 the (50,20) crystal
#   fails at 20 /s, overlaps pass 0.25 d.)
# - Passes: one pass of the dislocation takes b / (H shear_rate) = 1 / (18.2 shear_rate) s, a
#   strain of 1/18.2 = 0.055. 150000 steps of 8.9e-6 s = 1.34 s of shear are 6.1 passes at the
#   slowest rate (0.25 /s), whose runs take their full length; a run stops early only past a
#   strain of 0.5 (9 passes, 4.5 in the averaged second half) with its mu_b known to 3%.
# - Friction: mu_p = 0 (frictionless glide: almost no resistance at slow rates) and 0.1.
# - Relaxation: 30000 steps (0.27 s): at e = 0.4 the residual shear stress of both crystals
#   falls below 1e-6 of sigma_yy within 20000 steps (alpha 0.03 and 0.07 checked).

name: demo
store: demo.h5                 # created in the working directory

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s], the paper's (0.36 of the bound at alpha 0.07)

protocol:
  relaxation_steps: 30000
  shear_steps: 150000
  record_interval: 150         # 1000 records per full-length shear run, 165 per pass at 0.25 /s
  checkpoint_interval: 30000   # 5 checkpoints per full-length run (seconds of computing apart)
  adaptive_stop:
    target_relative_error: 0.03  # stop once error(mu_b) / |mu_b| <= 3%
    min_strain: 0.5              # never before 9 passes of the dislocation
    check_interval: 7500         # steps between two checks (50 records)
    window_fraction: 0.5         # the second half, as scripts/demo reduces (--window 0.5)

grid:
  sizes: [[50, 20], [100, 20]]
  alpha: [0.03, 0.05, 0.07]
  shear_rate: [0.25, 1, 5, 20]   # [1/s]
  friction: [0, 0.1]
  restitution: [0.4]
