# The study's claims that one size cannot test, on the study's protocol (as
# campaigns/paper-slice.yaml: 1e6 relaxation steps, 100 s of shear, a record every 10000
# steps, final 20%, adaptive stopping at 5%). docs/reproduction.md reads it together with the
# slice's (100,40) runs; scripts/reproduce sizes reruns it (resumable).
#
# v_d = L H shear_rate / b = N_x H shear_rate grows with the crystal at a fixed rate, while
# I does not, so sizes at rates that meet the slice's (100,40) runs in v_d/v_s differ from
# them in I by the size ratio, and sizes at the slice's rates meet them in I:
#   (400,40) at 0.075, 0.25 /s         meets (100,40) at 0.3, 1 /s in v_d/v_s (x4 in I);
#   (200,40) at 0.05, 0.15, 0.5 /s     meets them in v_d/v_s (x2 in I);
#   (100,80) at 0.05, 0.15, 0.5 /s     meets them within 1.2% (H ratio 81/41);
#   every size at 0.1 /s               meets (100,40) at 0.1 /s in I (v_d x2 to x4).
#   grid[0]  (400,40);  grid[1]  (200,40) and (100,80);  grid[2]  mu_p 1e-4 at 0.1 /s on (100,40)
#   (the slice has mu_p 0 ... 0.3 there).
# The low-rate end, whose runs take 40 s to 100 s of shear each ((400,40) at 0.01 and 0.025 /s,
# friction at 0.01 /s), is campaigns/paper-low-rate.yaml.

name: paper-sizes
store: paper-sizes.h5

material:                      # as in campaigns/paper.yaml
  density: 1000                # rho [kg/m^3]
  diameter: 1.0e-3             # d [m]
  youngs_modulus: 1.0e6        # E [Pa]
  poisson_ratio: 0.45          # nu

time_step: 8.9e-6              # [s], the study's (below every bound on this grid)

protocol:
  relaxation_steps: 1000000
  shear_steps: 11235956        # 100 s
  record_interval: 10000
  checkpoint_interval: 500000
  adaptive_stop:
    target_relative_error: 0.05
    min_strain: 1.0
    check_interval: 100000     # every 10 records (0.89 s)
    window_fraction: 0.2       # the study's final 20%

grid:
  - sizes: [[400, 40]]
    alpha: [0.05]
    shear_rate: [0.075, 0.1, 0.25]
    friction: [0]
    restitution: [0.4]
  - sizes: [[200, 40], [100, 80]]
    alpha: [0.05]
    shear_rate: [0.05, 0.1, 0.15, 0.5]
    friction: [0]
    restitution: [0.4]
  - sizes: [[100, 40]]
    alpha: [0.05]
    shear_rate: [0.1]
    friction: [1.0e-4]
    restitution: [0.4]
