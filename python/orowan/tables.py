"""Tables of the store as pandas DataFrames, with the datasets' labels in DataFrame.attrs.

A table is a group of equal-length 1-D datasets (one per column, row = run); the dimension
scale `run` among them (the row index) becomes the index. Fixed-length strings are decoded.
"""
import numpy as np
import pandas as pd

# The attributes store_schema.hpp writes on every dataset, copied into .attrs[<label>][column].
LABELS = ("units", "long_name", "description")

# Columns stored as small integer codes, read as the words the command line prints: pandas
# categoricals whose categories are in code order. The words are the dataset's CF attributes
# `flag_meanings` (space-separated, in the order of `flag_values`); these are the words of a
# store written before those attributes (store_schema.hpp: the same codes).
CODES = {
    "kind": ("relaxation", "shear"),
    "status": ("pending", "running", "done", "failed"),
}

# Series columns that count something: stored as float64 (NaN past a run's last record), read
# as integers.
COUNTS = ("step", "dislocation_count", "core_size")


def text(value):
    """An HDF5 attribute or string element as str (h5py gives bytes for fixed-length strings)."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind == "S":
        return value.astype(str)
    return value


def plain(value):
    """A numpy scalar attribute as a Python number or str."""
    value = text(value)
    return value.item() if isinstance(value, np.generic) else value


def labels_of(datasets):
    """{label: {name: value}} of the LABELS attributes of a {name: h5py.Dataset} mapping."""
    return {label: {name: text(dataset.attrs[label]) for name, dataset in datasets.items()
                    if label in dataset.attrs} for label in LABELS}


def code_words(name, dataset):
    """{code: word} of a coded column: from its flag_values / flag_meanings attributes, else
    (an older store) from CODES; None for a column that is not coded."""
    if "flag_meanings" in dataset.attrs:
        words = str(text(dataset.attrs["flag_meanings"])).split()
        values = np.asarray(dataset.attrs.get("flag_values", np.arange(len(words)))).ravel()
        if len(values) != len(words):
            raise ValueError(f"{dataset.name}: {len(values)} flag_values, {len(words)} "
                             "flag_meanings")
        return {int(value): word for value, word in zip(values, words)}
    if name in CODES:
        return dict(enumerate(CODES[name]))
    return None


def as_words(codes, words):
    """The integer `codes` as a pandas Categorical of `words` ({code: word}), in code order."""
    ordered = sorted(words)
    position = {code: k for k, code in enumerate(ordered)}
    return pd.Categorical.from_codes([position[int(code)] for code in np.asarray(codes)],
                                     categories=[words[code] for code in ordered])


def is_scale(dataset):
    return text(dataset.attrs.get("CLASS", b"")) == "DIMENSION_SCALE"


def read_table(group, index_name="run"):
    """The 1-D datasets of `group` as a DataFrame (strings decoded), labels in .attrs."""
    columns = {name: dataset for name, dataset in group.items()
               if dataset.ndim == 1 and not is_scale(dataset)}
    words = {name: code_words(name, dataset) for name, dataset in columns.items()}
    frame = pd.DataFrame({name: text(dataset[()]) if words[name] is None else
                          as_words(dataset[()], words[name]) for name, dataset in columns.items()})
    if index_name in group and is_scale(group[index_name]):
        frame.index = pd.Index(group[index_name][()], name=index_name)
    else:  # a store written before the dimension scales: the row number
        frame.index.name = index_name
    frame.attrs.update(labels_of(columns))
    return frame
