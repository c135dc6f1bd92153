#!/usr/bin/python3
"""Read one run of an orowan store with h5py (schema: docs/store.md).

    /usr/bin/python3 docs/read_store.py STORE            # the run table, one line per run
    /usr/bin/python3 docs/read_store.py STORE RUN_ID     # one run: parameters, series, state

While a campaign writes the store, run with HDF5_USE_FILE_LOCKING=FALSE (set below): h5py
then reads what the campaign has written so far.
"""
import os
import sys

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")  # before h5py loads HDF5

import h5py  # noqa: E402
import numpy as np  # noqa: E402

STATUS = {0: "pending", 1: "running", 2: "done", 3: "failed"}


def run_table(store):
    """The run table as a dict of numpy columns (pandas.DataFrame(run_table(f)) makes a frame)."""
    return {name: column[()] for name, column in store["results/runs"].items()}


def read_run(store, run_id):
    """Parameters, recorded series and final (or relaxed) particle state of one run."""
    runs = run_table(store)
    ids = [i.decode() for i in runs["id"]]
    row = ids.index(run_id)
    parameters = {name: column[row] for name, column in runs.items()}
    relaxations = int(np.sum(runs["kind"] == 0))
    particles = int(parameters["particle_count"])
    if parameters["kind"] == 0:  # relaxation: its relaxed state
        state_group, state_row, series = store["results/relaxed"], row, {}
    else:  # shear run: row in the shear tables = run row - number of relaxations
        state_group, state_row = store["results/final"], row - relaxations
        length = int(parameters["series_length"])
        series = {name: data[state_row, :length] for name, data in store["results/series"].items()}
    state = {name: data[state_row, :particles] for name, data in state_group.items()}
    return parameters, series, state


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as store:
        print(f"campaign {store.attrs['campaign_name'].decode()}, "
              f"format {store.attrs['format'].decode()} v{store.attrs['format_version']}")
        if len(sys.argv) == 2:
            runs = run_table(store)
            for row, run_id in enumerate(runs["id"]):
                kind = "relaxation" if runs["kind"][row] == 0 else "shear"
                print(f"{row:5d} {run_id.decode()} {kind:10s} N_x={runs['N_x'][row]} "
                      f"N_y={runs['N_y'][row]} alpha={runs['alpha'][row]:g} "
                      f"e={runs['restitution'][row]:g} rate={runs['shear_rate'][row]:g} "
                      f"mu_p={runs['friction'][row]:g} {STATUS[int(runs['status'][row])]}")
            return
        parameters, series, state = read_run(store, sys.argv[2])
        print("status", STATUS[int(parameters["status"])],
              "reason", parameters["failure_reason"].decode() or "-")
        if series:
            strain, sigma_xy, sigma_yy = series["strain"], series["sigma_xy"], series["sigma_yy"]
            last = slice(len(strain) * 4 // 5, None)  # final 20% of the records
            print(f"{len(strain)} records to strain {strain[-1]:.4g}; over the final 20%: "
                  f"mean sigma_xy {np.mean(sigma_xy[last]):.4g} Pa, "
                  f"mean sigma_yy {np.mean(sigma_yy[last]):.4g} Pa")
        print(f"{len(state['x'])} particles, mean contacts {np.mean(state['contacts']):.3f}")


if __name__ == "__main__":
    main()
