#!/usr/bin/python3
"""Read an orowan store with the orowan Python package (python/orowan; schema: docs/store.md).

    /usr/bin/python3 docs/read_store.py STORE            # the run table, one line per run
    /usr/bin/python3 docs/read_store.py STORE RUN_ID     # one run: status, series, state

The package reads a store while a campaign writes it (no HDF5 file lock). It is the installed
one (`pip install python/`), else the repository's python/ folder beside this script.
"""
import os
import sys

try:
    import orowan
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import orowan


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with orowan.open_store(sys.argv[1]) as store:
        runs = store.runs()
        if len(sys.argv) == 2:  # one line per run: row, id, kind, parameters, status
            for row, run in runs.iterrows():
                print(f"{row:5d} {run['id']} {run['kind']:10s} N_x={run['N_x']} N_y={run['N_y']} "
                      f"alpha={run['alpha']:g} restitution={run['restitution']:g} "
                      f"shear_rate={run['shear_rate']:g} friction={run['friction']:g} "
                      f"{run['status']}")
            units = runs.attrs["units"]
            print(f"units: shear_rate {units.get('shear_rate', '')}, L {units.get('L', '')}, time_step "
                  f"{units.get('time_step', '')}")
            return
        run = runs[runs["id"] == sys.argv[2]].iloc[0]
        print("status", run["status"], "reason", run["failure_reason"] or "-")
        if run["kind"] == orowan.store.SHEAR:  # a shear run: its records and final state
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
