#!/usr/bin/python3
"""Assertions on an orowan store for the campaign tests; exit 1 with a message if one fails.

    store_check.py STORE counts done=N failed=M [pending=K running=J]
    store_check.py STORE failed-with REASON_SUBSTRING     every failed run says why, at a step
    store_check.py STORE complete-series                 every done shear run holds all records
"""
import os
import sys

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402
import numpy as np  # noqa: E402

NAMES = {"pending": 0, "running": 1, "done": 2, "failed": 3}


def fail(message):
    print("store_check:", message)
    sys.exit(1)


def main():
    path, check, arguments = sys.argv[1], sys.argv[2], sys.argv[3:]
    with h5py.File(path, "r") as store:
        runs = {name: column[()] for name, column in store["results/runs"].items()}
        status = runs["status"]
        if check == "counts":
            for argument in arguments:
                name, expected = argument.split("=")
                found = int(np.sum(status == NAMES[name]))
                if found != int(expected):
                    fail(f"{path}: {found} runs {name}, expected {expected}")
        elif check == "failed-with":
            failed = np.flatnonzero(status == NAMES["failed"])
            if failed.size == 0:
                fail(f"{path}: no failed run")
            for row in failed:
                reason = runs["failure_reason"][row].decode()
                own = runs["failure_step"][row] > 0
                if arguments[0] not in reason and "its relaxation" not in reason:
                    fail(f"{path}: run {row} failed for '{reason}', expected '{arguments[0]}'")
                if "its relaxation" not in reason and not own:
                    fail(f"{path}: run {row} failed without a failure step")
                print(f"run {row} ({runs['id'][row].decode()}) failed at step "
                      f"{runs['failure_step'][row]}: {reason}")
        elif check == "complete-series":
            relaxations = int(np.sum(runs["kind"] == 0))
            strain = store["results/series/strain"][()]
            for row in np.flatnonzero((status == NAMES["done"]) & (runs["kind"] == 1)):
                expected = runs["steps"][row] // runs["record_interval"][row]
                series = strain[row - relaxations]
                if runs["series_length"][row] != expected or np.isnan(series[:expected]).any():
                    fail(f"{path}: shear run {row} holds {runs['series_length'][row]} records, "
                         f"expected {expected}")
                # strain = shear_rate * step * dt at every record (closed form, observables.hpp)
                steps = store["results/series/step"][row - relaxations, :expected]
                closed = runs["shear_rate"][row] * steps * runs["time_step"][row]
                if not np.allclose(series[:expected], closed, rtol=1e-12, atol=0):
                    fail(f"{path}: shear run {row}: strain is not shear_rate * step * dt")
        else:
            fail(f"unknown check {check}")
    print(f"store_check {check} {' '.join(arguments)}: ok")


if __name__ == "__main__":
    main()
