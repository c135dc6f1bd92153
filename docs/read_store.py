#!/usr/bin/python3
"""Read an orowan store with the orowan Python package (python/orowan; schema: docs/store.md).

    /usr/bin/python3 docs/read_store.py STORE            # the run table, one line per run
    /usr/bin/python3 docs/read_store.py STORE RUN_ID     # one run: status, series, state

The package reads a store while a campaign writes it (no HDF5 file lock).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import orowan  # noqa: E402

STATUS = {0: "pending", 1: "running", 2: "done", 3: "failed"}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with orowan.open_store(sys.argv[1]) as store:
        runs = store.runs()
        if len(sys.argv) == 2:
            columns = ["id", "kind", "N_x", "N_y", "alpha", "restitution", "shear_rate",
                       "friction", "status"]
            print(runs[columns].replace({"status": STATUS}).to_string())
            print("units:", {name: runs.attrs["units"][name] for name in columns})
            return
        run = runs[runs["id"] == sys.argv[2]].iloc[0]
        print("status", STATUS[int(run["status"])], "reason", run["failure_reason"] or "-")
        if run["kind"] == 1:  # a shear run: its records and final state
            series = store.series(run["id"])
            last = series.iloc[len(series) * 4 // 5:]  # the final 20% of the records
            units = series.attrs["units"]
            print(f"{len(series)} records to strain {series['strain'].iloc[-1]:.4g}; over the "
                  f"final 20%: mean sigma_xy {last['sigma_xy'].mean():.4g} "
                  f"{units['sigma_xy']}, mean sigma_yy {last['sigma_yy'].mean():.4g} "
                  f"{units['sigma_yy']}")
        state = store.state(run["id"])
        print(f"{len(state)} particles, mean contacts {state['contacts'].mean():.3f}")


if __name__ == "__main__":
    main()
