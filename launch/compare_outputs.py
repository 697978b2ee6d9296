#!/usr/bin/python3
"""Compares the HDF5 output of two porefrac runs bit for bit.

usage: /usr/bin/python3 launch/compare_outputs.py DIR_A DIR_B

Every *.h5 file in either run directory (particles.h5, fluid_NNNNNN.h5, probes.h5,
failures.h5, ...) must be in both, with the same groups, datasets and links (recursively), and
each dataset must have the same HDF5 type, dtype, shape and bytes (a.tobytes() == b.tobytes(),
so -0.0 against 0.0 and NaN payloads count), and each file, group and dataset the same
attributes. Object layout (chunking, compression, timestamps) is not compared.

Prints one line per difference (file, dataset, and for arrays how many elements differ, the max
abs difference and the first differing index), then "N files, M datasets identical" or
"K differences". A file that HDF5 cannot open (a run killed mid-write) is compared byte for byte.
Exit status: 0 identical, 1 different, 2 bad usage (a missing directory, no *.h5 file at all).
Needs Debian's /usr/bin/python3 (h5py, numpy).
"""
import os
import sys

import h5py
import numpy as np


def same(x, y):
    """True when two values read from HDF5 are identical, bit for bit."""
    if isinstance(x, h5py.Empty) or isinstance(y, h5py.Empty):
        return isinstance(x, h5py.Empty) and isinstance(y, h5py.Empty) and x.dtype == y.dtype
    x, y = np.asarray(x), np.asarray(y)
    if x.dtype != y.dtype or x.shape != y.shape:
        return False
    if x.dtype.hasobject:  # variable-length strings or sequences: element by element
        return all(same(p, q) for p, q in zip(x.reshape(-1), y.reshape(-1)))
    return x.tobytes() == y.tobytes()


def describe(a, b):
    """How two arrays of the same dtype and shape differ."""
    if a.ndim == 0:
        return f"value {a[()]!r} vs {b[()]!r}"
    if a.dtype.hasobject:
        return "values differ"
    n = a.size
    ab = np.ascontiguousarray(a).reshape(-1).view(np.uint8).reshape(n, -1)
    bb = np.ascontiguousarray(b).reshape(-1).view(np.uint8).reshape(n, -1)
    mask = (ab != bb).any(axis=1)
    first = tuple(int(i) for i in np.unravel_index(int(np.argmax(mask)), a.shape))
    text = f"{int(mask.sum())} of {n} elements differ"
    if a.dtype.kind in "biufc":
        wide = np.complex128 if a.dtype.kind == "c" else np.float64
        with np.errstate(all="ignore"):
            d = np.abs(a.reshape(-1)[mask].astype(wide) - b.reshape(-1)[mask].astype(wide))
        largest = np.nan if np.isnan(d).all() else np.nanmax(d)
        text += f", max abs diff {largest:.6g}, first at {first}: {a[first]!r} vs {b[first]!r}"
    else:
        text += f", first at {first}"
    return text


def items(group, prefix=""):
    """{path: object} for every link below group: Group, Dataset, Datatype or a soft/external
    link (compared by its target)."""
    out = {}
    for name in group:
        path = f"{prefix}/{name}"
        link = group.get(name, getlink=True)
        if isinstance(link, h5py.SoftLink):
            out[path] = ("soft link", link.path)
        elif isinstance(link, h5py.ExternalLink):
            out[path] = ("external link", link.filename, link.path)
        else:
            obj = group[name]
            out[path] = obj
            if isinstance(obj, h5py.Group):
                out.update(items(obj, path))
    return out


def compare_attrs(name, a, b, report):
    ka, kb = set(a.attrs.keys()), set(b.attrs.keys())
    for k in sorted(ka ^ kb):
        report(f"{name}: attribute {k!r} only in {'A' if k in ka else 'B'}")
    for k in sorted(ka & kb):
        if not same(a.attrs[k], b.attrs[k]):
            report(f"{name}: attribute {k!r} differs: {a.attrs[k]!r} vs {b.attrs[k]!r}")


def compare_dataset(name, a, b, report):
    if a.id.get_type() != b.id.get_type() or a.dtype != b.dtype:
        report(f"{name}: type {a.dtype} vs {b.dtype}")
    elif a.shape != b.shape:
        report(f"{name}: shape {a.shape} vs {b.shape}")
    else:
        x, y = a[()], b[()]
        if not same(x, y):
            report(f"{name}: {describe(np.asarray(x), np.asarray(y))}")


def compare_file(fname, path_a, path_b, report):
    """Compares one file; returns the number of datasets it holds."""
    try:
        fa, fb = h5py.File(path_a, "r"), h5py.File(path_b, "r")
    except OSError as e:
        with open(path_a, "rb") as a, open(path_b, "rb") as b:
            if a.read() != b.read():
                report(f"{fname}: not readable by HDF5 ({e}) and not byte-identical")
        return 0
    with fa, fb:
        ia, ib = items(fa), items(fb)
        for p in sorted(set(ia) ^ set(ib)):
            report(f"{fname}:{p}: only in {'A' if p in ia else 'B'}")
        compare_attrs(f"{fname}:/", fa, fb, report)
        datasets = 0
        for p in sorted(set(ia) & set(ib)):
            a, b, name = ia[p], ib[p], f"{fname}:{p}"
            if type(a) is not type(b):
                report(f"{name}: {type(a).__name__} vs {type(b).__name__}")
            elif isinstance(a, tuple):
                if a != b:
                    report(f"{name}: {a} vs {b}")
            elif isinstance(a, h5py.Datatype):
                if a.id != b.id:
                    report(f"{name}: named type {a.dtype} vs {b.dtype}")
            else:
                if isinstance(a, h5py.Dataset):
                    datasets += 1
                    compare_dataset(name, a, b, report)
                compare_attrs(name, a, b, report)
        return datasets


def main(argv):
    if len(argv) != 3 or not all(os.path.isdir(d) for d in argv[1:]):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        for d in argv[1:3]:
            if not os.path.isdir(d):
                print(f"compare_outputs: {d}: no such directory", file=sys.stderr)
        return 2
    dir_a, dir_b = argv[1], argv[2]
    files_a = {f for f in os.listdir(dir_a) if f.endswith(".h5")}
    files_b = {f for f in os.listdir(dir_b) if f.endswith(".h5")}
    if not files_a and not files_b:
        print(f"compare_outputs: no *.h5 file in {dir_a} or {dir_b}", file=sys.stderr)
        return 2
    differences = []

    def report(line):
        differences.append(line)
        print(line)

    for f in sorted(files_a ^ files_b):
        report(f"{f}: only in {dir_a if f in files_a else dir_b}")
    datasets = 0
    for f in sorted(files_a & files_b):
        datasets += compare_file(f, os.path.join(dir_a, f), os.path.join(dir_b, f), report)
    if differences:
        print(f"{len(differences)} differences")
        return 1
    print(f"{len(files_a)} files, {datasets} datasets identical")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
