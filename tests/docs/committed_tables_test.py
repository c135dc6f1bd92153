"""Every committed table parses: each CSV under DIR has, on every row, as many fields as its
header (Python's csv module) and pandas reads it with the header's columns and row count.
A text field with an unquoted comma, or a row with a missing field, fails here with its line.
Usage: committed_tables_test.py DIR
"""
import csv
import glob
import os
import sys

import pandas

directory = sys.argv[1]
paths = sorted(glob.glob(os.path.join(directory, "**", "*.csv"), recursive=True))
failures = []
for path in paths:
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            failures.append(f"{path}:{line}: {len(row)} fields, header has {len(header)}")
    frame = pandas.read_csv(path)
    if list(frame.columns) != header or len(frame) != len(rows) - 1:
        failures.append(f"{path}: pandas reads {frame.shape}, expected {len(rows) - 1} x {len(header)}")
if not paths:
    failures.append(f"{directory}: no CSV file found")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"OK: {len(paths)} tables parse")
