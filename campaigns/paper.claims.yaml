# The study's claims, each as a statistic of reduced tables with the study's value and the rule
# of its verdict (`orowan claims`, format: docs/reduce.md "Claims"). Evaluated on the slice,
# the sizes and the low-rate campaigns together:
#   orowan claims campaigns/paper.claims.yaml bench/results/paper-slice/paper-slice.reduced.csv \
#     bench/results/paper-sizes/*.reduced.csv
# docs/reproduction.md is generated from this file and those tables (scripts/generate_reports).
#
# Rules chosen here, the same for every claim of a kind:
#   - a value the study gives as a number holds within 2 errors of ours or within the stated
#     relative tolerance (15% for a fitted constant, 20% for a level read off a plateau);
#   - "flat" is |d log mu_b / d log shear_rate| < 0.25 (less than a factor 1.8 per decade);
#   - "organised better" is a smaller collapse measure Q (reduce/collapse.hpp) than the
#     baselines', on the same runs, across at least two sizes;
#   - every claim uses the study's window (final 20%) and only numerically valid runs with one
#     measured dislocation, unless it says otherwise.

claims:
  - id: plateau-level
    statement: "At the lowest rates mu_b lies on a plateau between 1e-4 and 1e-3 (mu_p = 0)"
    select: {friction: 0, restitution: 0.4, shear_rate: {max: 0.01}, window: 0.2, valid: true,
             regime: single}
    statistic: {kind: range, of: mu_b}
    study: {range: [1.0e-4, 1.0e-3]}

  - id: plateau-inertial-range
    statement: "The frictionless sweep spans I ~ 1e-6 ... 1e-3"
    select: {friction: 0, restitution: 0.4, window: 0.2, valid: true}
    statistic: {kind: range, of: inertial_number}
    study: {range: [1.0e-6, 1.0e-3], tolerance: {relative: 0.5}, text: "~1e-6 ... 1e-3"}

  - id: plateau-level-400
    statement: "At (400,40) the plateau is mu_b ~ 8.4e-4 (mu_0 of the plateau fit; at <= 0.01 /s)"
    select: {sizes: [[400, 40]], alpha: 0.05, friction: 0, restitution: 0.4,
             shear_rate: {max: 0.01}, window: 0.2, valid: true, regime: single, lowest_rates: 1}
    statistic: {kind: value, of: mu_b}
    study: {value: 8.4e-4, tolerance: {errors: 2, relative: 0.2}}

  - id: plateau-flat-400
    # The three lowest (400,40) rates run: 0.01, 0.025 and 0.075 /s. The study's 0.003 /s was
    # cut for the budget (campaigns/paper-low-rate.yaml), and two points give a slope without
    # an error, so the range reaches 0.075 /s (v_d/v_s of (100,40) at 0.3 /s): a stricter test.
    statement: "At (400,40) mu_b is flat at the lowest rates (its three lowest run: 0.01 ... 0.075 /s)"
    select: {sizes: [[400, 40]], alpha: 0.05, friction: 0, restitution: 0.4,
             shear_rate: {max: 0.075}, window: 0.2, valid: true, regime: single, lowest_rates: 3}
    statistic: {kind: fit, model: power, x: shear_rate, y: mu_b, parameter: exponent}
    study: {range: [-0.25, 0.25], text: "flat: |exponent| < 0.25"}

  - id: plateau-flat-100
    statement: "The same flatness at (100,40) (its lowest rates, <= 0.03 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, friction: 0, restitution: 0.4,
             shear_rate: {max: 0.03}, window: 0.2, valid: true, regime: single, lowest_rates: 3}
    statistic: {kind: fit, model: power, x: shear_rate, y: mu_b, parameter: exponent}
    study: {range: [-0.25, 0.25], text: "flat: |exponent| < 0.25"}

  - id: collapse-sizes
    statement: "mu_b is organised by v_d/v_s better than by I or by the shear rate alone, across sizes (alpha 0.05)"
    select: {alpha: 0.05, friction: 0, restitution: 0.4, window: 0.2, valid: true, regime: single}
    statistic: {kind: collapse, variable: v_d_over_v_s, baselines: [inertial_number, shear_rate]}
    study: {better_than_baselines: true}
    requires: {distinct: {size: 2}}

  - id: collapse-all
    statement: "The same over every frictionless run at e 0.4 (all alpha and sizes)"
    select: {friction: 0, restitution: 0.4, window: 0.2, valid: true, regime: single}
    statistic: {kind: collapse, variable: v_d_over_v_s, baselines: [inertial_number, shear_rate]}
    study: {better_than_baselines: true}
    requires: {distinct: {size: 2}}

  - id: damping-c0-0.1
    statement: "The linear rise scales with kappa alpha^{1/2}: c_0 = 0.33 (joint fit over e at 0.1 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, friction: 0, shear_rate: 0.1, window: 0.2,
             valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: kappa * alpha^0.5 * v_d_over_v_s, parameter: slope}
    study: {value: 0.33, tolerance: {errors: 2, relative: 0.15}}
    requires: {distinct: {restitution: 3}}

  - id: damping-c0-1
    statement: "The same at 1 /s"
    select: {sizes: [[100, 40]], alpha: 0.05, friction: 0, shear_rate: 1, window: 0.2,
             valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: kappa * alpha^0.5 * v_d_over_v_s, parameter: slope}
    study: {value: 0.33, tolerance: {errors: 2, relative: 0.15}}
    requires: {distinct: {restitution: 3}}

  - id: damping-c0-e0.4
    statement: "c_0 = 0.33 at e 0.4 alone, over the linear regime (0.03 ... 0.3 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, friction: 0, restitution: 0.4,
             shear_rate: {min: 0.03, max: 0.3}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: kappa * alpha^0.5 * v_d_over_v_s, parameter: slope}
    study: {value: 0.33, tolerance: {errors: 2, relative: 0.15}}

  - id: damping-c0-e0.8
    statement: "c_0 = 0.33 at e 0.8 alone, over the linear regime (0.03 ... 0.3 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, friction: 0, restitution: 0.8,
             shear_rate: {min: 0.03, max: 0.3}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: kappa * alpha^0.5 * v_d_over_v_s, parameter: slope}
    study: {value: 0.33, tolerance: {errors: 2, relative: 0.15}}

  - id: cubic-rise
    statement: "A roughly cubic rise of mu_b as v_d/v_s approaches 1 (alpha 0.05, v_d/v_s >= 0.2)"
    select: {alpha: 0.05, friction: 0, restitution: 0.4, v_d_over_v_s: {min: 0.2}, window: 0.2,
             valid: true}
    statistic: {kind: fit, model: power, x: v_d_over_v_s, y: mu_b, parameter: exponent}
    study: {value: 3, tolerance: {relative: 0.34}, text: "~3 (2 ... 4)"}

  - id: breakdown-threshold
    statement: "One dislocation carries the slip while N(6-Z) alpha^{3/2} <= 0.5"
    select: {window: 0.2, valid: true}
    statistic: {kind: threshold, of: scaled_deficit, class: measured_single_dislocation}
    study: {inside: 0.5}

  - id: friction-slope-low-rate
    statement: "Friction raises the plateau linearly, slope c = 2.8 (e 0.4, low rate: 0.01 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, restitution: 0.4, shear_rate: 0.01,
             friction: {max: 0.1}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: friction, y: mu_b, parameter: slope}
    study: {value: 2.8, tolerance: {errors: 2, relative: 0.15}}

  - id: friction-slope-low-rate-small-mu
    statement: "The same slope c = 2.8 at small mu_p (<= 1e-3) at the low rate (0.01 /s)"
    select: {sizes: [[100, 40]], alpha: 0.05, restitution: 0.4, shear_rate: 0.01,
             friction: {max: 1.0e-3}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: friction, y: mu_b, parameter: slope}
    study: {value: 2.8, tolerance: {errors: 2, relative: 0.15}}

  - id: friction-slope-small-mu
    statement: "The same slope c = 2.8 at small mu_p (<= 1e-3) at 0.1 /s"
    select: {sizes: [[100, 40]], alpha: 0.05, restitution: 0.4, shear_rate: 0.1,
             friction: {max: 1.0e-3}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: friction, y: mu_b, parameter: slope}
    study: {value: 2.8, tolerance: {errors: 2, relative: 0.15}}

  - id: friction-slope-0.1
    statement: "The same slope c = 2.8 up to mu_p 0.1 at 0.1 /s"
    select: {sizes: [[100, 40]], alpha: 0.05, restitution: 0.4, shear_rate: 0.1,
             friction: {max: 0.1}, window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: linear, x: friction, y: mu_b, parameter: slope}
    study: {value: 2.8, tolerance: {errors: 2, relative: 0.15}}

  - id: law-mu_0
    statement: "Empirical law mu_b = mu_0 + c_mu mu_p + c_0 kappa alpha^{1/2} v_d/v_s + c_1 (v_d/v_s)^3: mu_0 = 2.3e-4"
    select: {window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: empirical, parameter: mu_0}
    study: {value: 2.3e-4, tolerance: {errors: 2, relative: 0.15}}

  - id: law-c_mu
    statement: "Empirical law: c_mu = 2.0"
    select: {window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: empirical, parameter: c_mu}
    study: {value: 2.0, tolerance: {errors: 2, relative: 0.15}}

  - id: law-c_0
    statement: "Empirical law: c_0 = 0.33"
    select: {window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: empirical, parameter: c_0}
    study: {value: 0.33, tolerance: {errors: 2, relative: 0.15}}

  - id: law-c_1
    statement: "Empirical law: c_1 = 0.72"
    select: {window: 0.2, valid: true, regime: single}
    statistic: {kind: fit, model: empirical, parameter: c_1}
    study: {value: 0.72, tolerance: {errors: 2, relative: 0.15}}

  - id: window-robustness
    statement: "mu_b is robust to the averaging window: final 20% against final 50%"
    select: {window: 0.2, valid: true, regime: single}
    statistic: {kind: paired, of: mu_b, against: {window: 0.5}, match: [id]}
    study: {below: 0.05, text: "robust: |change| < 5%"}
