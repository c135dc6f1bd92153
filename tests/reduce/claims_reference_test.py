"""`orowan claims` on the committed slice table against an independent computation.

Reference: numpy and pandas on the same CSV (numpy.polyfit for the unweighted lines, min/max
for ranges), tolerances 1e-9 relative (the same arithmetic in another order). Also: the collapse
claims are untested at one size and say so, and the JSON output parses with a verdict per claim.
Usage: claims_reference_test.py OROWAN CLAIMS_FILE SLICE_CSV
"""
import json
import subprocess
import sys

import numpy as np
import pandas as pd

orowan, claims_file, slice_csv = sys.argv[1:4]
out = subprocess.run([orowan, "claims", claims_file, slice_csv, "--format", "json"],
                     check=True, capture_output=True, text=True).stdout
results = {r["id"]: r for r in json.loads(out)}
table = pd.read_csv(slice_csv)
valid = table[(table.numerically_valid == 1) & (table.measured_single_dislocation == 1)]
failures = []


def expect_close(name, got, want, rel=1e-9):
    if not np.isclose(got, want, rtol=rel, atol=0):
        failures.append(f"{name}: orowan {got!r}, reference {want!r}")


# c_0 from the joint fit over e at 0.1 /s: slope of mu_b against kappa alpha^0.5 v_d/v_s.
rows = valid[(valid.alpha == 0.05) & (valid.friction == 0) & (valid.shear_rate == 0.1)]
x = rows.kappa * np.sqrt(rows.alpha) * rows.v_d_over_v_s
slope, intercept = np.polyfit(x, rows.mu_b, 1)
expect_close("damping-c0-0.1", results["damping-c0-0.1"]["value"], slope)
if results["damping-c0-0.1"]["runs"] != len(rows):
    failures.append("damping-c0-0.1: run count")

# The friction slope at 0.1 /s over mu_p <= 0.1.
rows = valid[(valid.alpha == 0.05) & (valid.restitution == 0.4) & (valid.shear_rate == 0.1)
             & (valid.friction <= 0.1)]
slope, _ = np.polyfit(rows.friction, rows.mu_b, 1)
expect_close("friction-slope-0.1", results["friction-slope-0.1"]["value"], slope)
# Its verdict by the file's rule: within 2 errors or 15% of 2.8.
error = results["friction-slope-0.1"]["error"]
holds = abs(slope - 2.8) <= max(2 * error, 0.15 * 2.8)
if (results["friction-slope-0.1"]["verdict"] == "holds") != holds:
    failures.append("friction-slope-0.1: verdict does not follow its rule")

# The plateau's range of mu_b at rates <= 0.01 /s, frictionless, e 0.4.
rows = valid[(valid.friction == 0) & (valid.restitution == 0.4) & (valid.shear_rate <= 0.01)]
expect_close("plateau-level low", results["plateau-level"]["low"], rows.mu_b.min())
expect_close("plateau-level high", results["plateau-level"]["high"], rows.mu_b.max())

for claim in ("collapse-sizes", "collapse-all"):
    r = results[claim]
    if r["verdict"] != "untested" or "(100,40): the claim needs >= 2" not in r["reason"]:
        failures.append(f"{claim}: expected untested at one size, got {r['verdict']}: {r['reason']}")

if any(r["verdict"] not in ("holds", "differs", "untested") for r in results.values()):
    failures.append("a verdict outside holds / differs / untested")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"OK: {len(results)} claims; fits, ranges and verdicts agree with numpy/pandas")
