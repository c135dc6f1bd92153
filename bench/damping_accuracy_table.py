"""The tables of docs/performance.md, "Damping beyond the spin bound" and "A larger step where
the bounds allow it", from the CSV rows of
bench/damping_accuracy.cpp: every run of a cell against the cell's reference variant (today's
scheme at 0.25 dt_0), whatever order the runs were made in, with the acceptance rule
|bias| <= max(2 combined errors, 0.3% of the reference) and valid measures.

Usage: /usr/bin/python3 bench/damping_accuracy_table.py OUT.csv IN.csv [IN.csv ...]
writes OUT.csv (the rows with their reference columns recomputed) and prints the markdown table.
"""
import sys

import pandas

REFERENCE = "explicit:0.25dt0"
CELL = ["cells_x", "rows", "alpha", "restitution", "friction", "shear_rate"]


def markdown_table(rows):
    """The lines of the markdown table of `rows` (a DataFrame with this script's columns)."""
    lines = ["| size | alpha | e | mu_p | rate | variant | dt/dt_0 | mu_b | bias | in errors | measures | accepted |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in rows.iterrows():
        is_reference = r.variant == REFERENCE
        lines.append(
            f"| ({r.cells_x},{r.rows}) | {r.alpha:g} | {r.restitution:g} | {r.friction:g} | "
            f"{r.shear_rate:g} | {r.variant} | {r.dt_over_dt0:.2f} | {r.mu_b:.5g} ± {r.mu_b_error:.2g} | "
            + ("reference | | " if is_reference else f"{100 * r.bias:+.3f}% | {r.bias_in_errors:+.1f} | ")
            + f"{'valid' if r.measures_valid else 'flagged'} | "
            + ("" if is_reference else ("yes" if r.accepted else "**no**"))
            + " |"
        )
    return lines


def main():
    output, inputs = sys.argv[1], sys.argv[2:]
    runs = pandas.concat([pandas.read_csv(path) for path in inputs], ignore_index=True)
    runs = runs.drop_duplicates(subset=CELL + ["variant"], keep="last")
    reference = runs[runs.variant == REFERENCE].set_index(CELL)[["mu_b", "mu_b_error"]]
    rows = runs.join(reference, on=CELL, rsuffix="_ref")
    rows["reference_mu_b"] = rows.mu_b_ref
    rows["reference_mu_b_error"] = rows.mu_b_error_ref
    difference = rows.mu_b - rows.reference_mu_b
    combined = (rows.mu_b_error**2 + rows.reference_mu_b_error**2) ** 0.5
    rows["bias"] = difference / rows.reference_mu_b
    rows["bias_in_errors"] = difference / combined
    tolerance = pandas.concat([2.0 * combined, 0.003 * rows.reference_mu_b.abs()], axis=1).max(axis=1)
    rows["accepted"] = (
        (difference.abs() <= tolerance) & (rows.measures_valid == 1) & (rows.failed == 0)
    ).astype(int)
    rows = rows.drop(columns=["mu_b_ref", "mu_b_error_ref"]).sort_values(CELL + ["variant"])
    rows.to_csv(output, index=False, float_format="%.6g")
    print("\n".join(markdown_table(rows)))


if __name__ == "__main__":
    main()
