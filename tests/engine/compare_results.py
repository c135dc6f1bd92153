#!/usr/bin/python3
"""Exit 0 if two stores hold bit-identical /results (every dataset: same dtype, shape and
bytes, so NaN fills compare equal too), else print the differences and exit 1.

    compare_results.py A.h5 B.h5
"""
import os
import sys

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py  # noqa: E402


def datasets(store):
    found = {}
    store["results"].visititems(
        lambda name, item: found.__setitem__(name, item) if isinstance(item, h5py.Dataset) else None)
    return found


def main():
    first, second = sys.argv[1], sys.argv[2]
    with h5py.File(first, "r") as a, h5py.File(second, "r") as b:
        left, right = datasets(a), datasets(b)
        problems = [f"only in {first}: /results/{n}" for n in sorted(set(left) - set(right))]
        problems += [f"only in {second}: /results/{n}" for n in sorted(set(right) - set(left))]
        for name in sorted(set(left) & set(right)):
            x, y = left[name][()], right[name][()]
            if x.dtype != y.dtype or x.shape != y.shape:
                problems.append(f"/results/{name}: {x.dtype}{x.shape} vs {y.dtype}{y.shape}")
            elif x.tobytes() != y.tobytes():
                differing = (x != y).sum() if x.dtype.kind != "f" else (
                    (x.view(f"u{x.dtype.itemsize}") != y.view(f"u{y.dtype.itemsize}")).sum())
                problems.append(f"/results/{name}: {differing} of {x.size} elements differ")
        if len(left) < 30:
            problems.append(f"only {len(left)} datasets under /results: not a complete store")
    for problem in problems:
        print(problem)
    print(f"compared {len(left)} datasets of /results: "
          f"{'identical' if not problems else 'DIFFERENT'}")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
