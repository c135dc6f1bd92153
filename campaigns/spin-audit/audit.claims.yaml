# The time-step audit's statements as claims (`orowan claims`, docs/reduce.md "Claims"),
# evaluated on the reduced tables of campaigns/spin-audit/*.yaml (second half of each series:
# reduced with --window 0.5):
#   orowan claims campaigns/spin-audit/audit.claims.yaml bench/results/spin-audit/*.reduced.csv
# docs/time-step-audit.md is generated from it (scripts/generate_reports.py).
# A run is matched with the same cell (size, alpha, rate, mu_p, e) at the reference step,
# 0.45 dt_spin (time_step < 5e-6 s here); the study's step is 8.9e-6 s; the stable policy's
# 0.9 dt_spin lies between. Bias = (mu_b at the step - mu_b at the reference) / reference.

claims:
  - id: flagged-high-rate
    statement: "The validity verdict flags every run at the study's step above dt_spin (1 and 3 /s)"
    select: {time_step: {min: 8.8e-6}, shear_rate: {min: 1}, window: 0.5}
    statistic: {kind: range, of: numerically_valid}
    study: {range: [0, 0], text: "every run flagged (numerically_valid 0)"}

  - id: reference-valid
    statement: "Every run at the stable policy and at half of it is valid"
    select: {time_step: {max: 8.0e-6}, window: 0.5}
    statistic: {kind: range, of: numerically_valid}
    study: {range: [1, 1], text: "every run valid (numerically_valid 1)"}

  - id: stable-converged
    statement: "The stable policy's step (0.9 dt_spin) gives the reference mu_b to 0.3% for mu_p <= 0.1"
    select: {time_step: {min: 5.0e-6, max: 8.0e-6}, friction: {max: 0.1}, window: 0.5}
    statistic: {kind: paired, of: mu_b, against: {time_step: {max: 5.0e-6}},
                match: [N_x, N_y, alpha, shear_rate, friction, restitution]}
    study: {below: 0.003, text: "|bias| < 0.3%"}

  - id: bias-high-rate-0.1
    statement: "Beyond dt_spin, mu_b is biased high at mu_p 0.1 (1 and 3 /s, alpha 0.07 and 0.09)"
    select: {time_step: {min: 8.8e-6}, shear_rate: {min: 1}, friction: 0.1, alpha: [0.07, 0.09],
             window: 0.5}
    statistic: {kind: paired, of: mu_b, against: {time_step: {max: 5.0e-6}},
                match: [N_x, N_y, alpha, shear_rate, friction, restitution], summary: range}
    study: {above: 0, text: "bias > 0"}

  - id: bias-high-rate-0.01
    statement: "The same at mu_p 1e-2 (1 and 3 /s, alpha 0.07 and 0.09)"
    select: {time_step: {min: 8.8e-6}, shear_rate: {min: 1}, friction: 0.01, alpha: [0.07, 0.09],
             window: 0.5}
    statistic: {kind: paired, of: mu_b, against: {time_step: {max: 5.0e-6}},
                match: [N_x, N_y, alpha, shear_rate, friction, restitution], summary: range}
    study: {above: 0, text: "bias > 0"}

  - id: flagged-low-rate
    statement: "The verdict flags every run at the study's step at low rates (0.03 and 0.1 /s)"
    select: {time_step: {min: 8.8e-6}, shear_rate: {max: 0.1}, window: 0.5}
    statistic: {kind: range, of: numerically_valid}
    study: {range: [0, 0], text: "every run flagged (numerically_valid 0)"}

  - id: bias-low-rate-0.1
    statement: "At low rates (0.03, 0.1 /s) the bias at mu_p 0.1 lies in the range measured at 1 and 3 /s"
    select: {time_step: {min: 8.8e-6}, shear_rate: {max: 0.1}, friction: 0.1, alpha: [0.07, 0.09],
             window: 0.5}
    statistic: {kind: paired, of: mu_b, against: {time_step: {max: 5.0e-6}},
                match: [N_x, N_y, alpha, shear_rate, friction, restitution], summary: range}
    study: {within_claim: bias-high-rate-0.1}

  - id: bias-low-rate-0.01
    statement: "At low rates the bias at mu_p 1e-2 lies in the range measured at 1 and 3 /s"
    select: {time_step: {min: 8.8e-6}, shear_rate: {max: 0.1}, friction: 0.01, alpha: [0.07, 0.09],
             window: 0.5}
    statistic: {kind: paired, of: mu_b, against: {time_step: {max: 5.0e-6}},
                match: [N_x, N_y, alpha, shear_rate, friction, restitution], summary: range}
    study: {within_claim: bias-high-rate-0.01}
