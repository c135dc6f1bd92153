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
        if len(sys.argv) == 2:  # one line per run: row, id, kind, parameters, status
            for row, run in runs.iterrows():
                kind = "shear" if run["kind"] == 1 else "relaxation"
                print(f"{row:5d} {run['id']} {kind:10s} N_x={run['N_x']} N_y={run['N_y']} "
                      f"alpha={run['alpha']:g} e={run['restitution']:g} "
                      f"rate={run['shear_rate']:g} mu_p={run['friction']:g} "
                      f"{STATUS[int(run['status'])]}")
            units = runs.attrs["units"]
            print(f"units: rate {units.get('shear_rate', '')}, L {units.get('L', '')}, time_step "
                  f"{units.get('time_step', '')}")
            return
        run = runs[runs["id"] == sys.argv[2]].iloc[0]
        print("status", STATUS[int(run["status"])], "reason", run["failure_reason"] or "-")
        if run["kind"] == 1:  # a shear run: its records and final state
            series = store.series(run["id"])
            last = series.iloc[len(series) * 4 // 5:]  # the final 20% of the records
            units = series.attrs["units"]  # empty for a store written before the labels
            print(f"{len(series)} records to strain {series['strain'].iloc[-1]:.4g}; over the "
                  f"final 20%: mean sigma_xy {last['sigma_xy'].mean():.4g} "
                  f"{units.get('sigma_xy', '')}, mean sigma_yy {last['sigma_yy'].mean():.4g} "
                  f"{units.get('sigma_yy', '')}")
        state = store.state(run["id"])
        print(f"{len(state)} particles, mean contacts {state['contacts'].mean():.3f}")


if __name__ == "__main__":
    main()
