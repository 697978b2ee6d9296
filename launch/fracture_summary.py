#!/usr/bin/python3
"""Fracture summary of a run directory: failure counts, breakthrough time, sample statistics.

usage: /usr/bin/python3 launch/fracture_summary.py OUT [--outlet SIDE] [--update-summary]

  OUT               run directory holding failures.h5 (coupler) and sample.h5 (the sample mesh)
  --outlet SIDE     the outlet side of the sample: x_high (default), x_low, y_high or y_low
  --update-summary  also merge the summary as key "fracture" into OUT/summary.json (created if
                    absent; written to a temporary file, then renamed). The coupler rewrites
                    summary.json when a run ends, so run this after the run.

Prints the summary as JSON. Exit status 2, with a one-line message naming the file, when an
input is missing or malformed.

Breakthrough: the fracture graph has the mesh vertices as nodes and, as edges, the mesh edges
that are pre-cracked or whose bond (failures.h5 `bond`, matched to sample.h5 `bond`) has broken.
Failures are applied one by one in time order (stable for ties) to a union-find; the
breakthrough time is the time of the first failure after which one connected component holds
both a source vertex and an outlet vertex. Sources are the hole-rim vertices (distance to
hole_centre within 1e-6 relative of hole_radius) and the pre-crack where it touches the hole (a
pre-cracked edge's vertex within 1e-3 relative of the rim); in a sample without a hole the whole
pre-crack is the source. A pre-crack away from the hole is part of the fracture graph but no
source. Outlet vertices lie on the outlet side (coordinate within 1e-6 of the vertex extent of
the extreme value). If the pre-crack alone connects them, the breakthrough time is 0. An
isolated crack that reaches neither the hole nor a fed pre-crack never counts.
A small union-find does the incremental connectivity, which is all this summary needs (the
fracture tree and q_m are launch/fracture_analysis.py's).

Summary keys: failures {total, tensile, shear, shear_fraction, first_break_time,
last_break_time, unmatched_bonds}, breakthrough_time, breakthrough_failure (1-based index, in
time order, of the failure that completed the path), outlet, sample {elements, interior_edges,
boundary_edges, min_angle_deg, threshold {count, mean, std, min, max, h_s}}, fracture_length
{total, broken, precracked} in m. Threshold statistics are over the bonded edges with a finite
threshold; std is the population standard deviation and h_s = std / mean. Times are in s; a
quantity that does not exist (no failure, no breakthrough) is null.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import h5py
import numpy as np

TENSILE, SHEAR = 0, 1
OUTLETS = ("x_high", "x_low", "y_high", "y_low")
FAILURE_SETS = ("time", "position", "eps_n", "eps_t", "step", "bond", "particle_a",
                "particle_b", "mode")
SAMPLE_SETS = ("vertices", "triangles", "particle", "cores", "edges", "edge_triangles",
               "precracked", "bond", "threshold")


class InputError(Exception):
    """A missing or malformed input file; the message names the file."""


def _fail(path, why):
    raise InputError(f"{path}: {why}")


def _read_sets(path, names, attrs=False):
    """The named datasets of an HDF5 file (and its root attributes under 'attrs')."""
    if not os.path.isfile(path):
        _fail(path, "missing")
    try:
        with h5py.File(path, "r") as f:
            missing = [n for n in names if n not in f]
            if missing:
                _fail(path, "malformed: no dataset " + ", ".join(missing))
            d = {n: f[n][()] for n in names}
            if attrs:
                d["attrs"] = {k: f.attrs[k] for k in f.attrs}
    except OSError as e:
        _fail(path, f"cannot read ({e})")
    return d


def load_failures(path):
    """failures.h5 as a dict of arrays, sorted by time (stable, so ties keep log order)."""
    d = _read_sets(path, FAILURE_SETS)
    n = d["time"].shape[0]
    if d["position"].shape != (n, 3) or any(d[k].shape != (n,) for k in FAILURE_SETS
                                            if k != "position"):
        _fail(path, "malformed: datasets differ in length")
    order = np.argsort(d["time"], kind="stable")
    return {k: v[order] for k, v in d.items()}


def load_sample(path):
    """sample.h5 as a dict of arrays plus its root attributes under 'attrs'."""
    s = _read_sets(path, SAMPLE_SETS, attrs=True)
    v, t, e = s["vertices"], s["triangles"], s["edges"]
    ne = e.shape[0] if e.ndim == 2 else -1
    if v.ndim != 2 or v.shape[1] != 2 or t.ndim != 2 or t.shape[1] != 3 or e.ndim != 2 or \
            e.shape[1] != 2:
        _fail(path, "malformed: vertices, triangles or edges have the wrong shape")
    if s["cores"].shape != (t.shape[0], 3, 2) or s["particle"].shape != (t.shape[0],):
        _fail(path, "malformed: cores or particle do not match triangles")
    if s["edge_triangles"].shape != (ne, 2) or any(
            s[k].shape != (ne,) for k in ("precracked", "bond", "threshold")):
        _fail(path, "malformed: per-edge datasets do not match edges")
    if ne and (e.min() < 0 or e.max() >= v.shape[0]):
        _fail(path, "malformed: edge vertex id out of range")
    if ("hole_centre" in s["attrs"]) != ("hole_radius" in s["attrs"]):
        _fail(path, "malformed: hole_centre and hole_radius go together")
    return s


class UnionFind:
    """Disjoint sets over n items, each root carrying (touches source, touches outlet)."""

    def __init__(self, source, outlet):
        self.parent = list(range(len(source)))
        self.source = [bool(x) for x in source]
        self.outlet = [bool(x) for x in outlet]

    def find(self, a):
        root = a
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[a] != root:
            self.parent[a], a = root, self.parent[a]
        return root

    def union(self, a, b):
        """Joins the sets of a and b; True if the joined set touches source and outlet."""
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra
            self.source[ra] = self.source[ra] or self.source[rb]
            self.outlet[ra] = self.outlet[ra] or self.outlet[rb]
        return self.source[ra] and self.outlet[ra]


def hole_of(sample):
    """(centre, radius) of the injection hole, or None for a sample without one."""
    a = sample["attrs"]
    if "hole_radius" not in a or not float(a["hole_radius"]) > 0:
        return None
    return np.asarray(a["hole_centre"], dtype=float).reshape(2), float(a["hole_radius"])


def source_vertices(sample):
    """Mask of the vertices the injected fluid reaches from the start: the hole rim and the
    pre-crack where it touches the hole; without a hole, the whole pre-crack."""
    v = sample["vertices"]
    pre = np.zeros(len(v), dtype=bool)
    pre[sample["edges"][sample["precracked"] != 0].ravel()] = True
    hole = hole_of(sample)
    if hole is None:
        return pre
    centre, radius = hole
    d = np.hypot(v[:, 0] - centre[0], v[:, 1] - centre[1])
    # A crack end on the rim may sit a mesher tolerance off it: the looser bound lets such a
    # crack count as fed; its other vertices join through the pre-cracked edges.
    return (np.abs(d - radius) <= 1e-6 * radius) | (pre & (d <= radius * (1 + 1e-3)))


def outlet_vertices(sample, outlet="x_high"):
    if outlet not in OUTLETS:
        raise ValueError(f"outlet must be one of {', '.join(OUTLETS)}")
    v = sample["vertices"]
    c = v[:, 0 if outlet[0] == "x" else 1]
    edge = c.max() if outlet.endswith("high") else c.min()
    tol = 1e-6 * max(np.ptp(v[:, 0]), np.ptp(v[:, 1]), 1e-300)
    return np.abs(c - edge) <= tol


def edge_of_bond(sample):
    """Map bond id -> edge index."""
    return {int(b): i for i, b in enumerate(sample["bond"]) if b >= 0}


def edge_lengths(sample, which):
    v, e = sample["vertices"], sample["edges"][which]
    return np.hypot(*(v[e[:, 0]] - v[e[:, 1]]).T)


def broken_edges(sample, failures, until=math.inf):
    """Indices of the edges whose bond broke at or before `until` (each edge once)."""
    lookup = edge_of_bond(sample)
    out = []
    seen = set()
    for b, t in zip(failures["bond"], failures["time"]):
        i = lookup.get(int(b))
        if t <= until and i is not None and i not in seen:
            seen.add(i)
            out.append(i)
    return np.array(out, dtype=int)


def breakthrough(sample, failures, outlet="x_high"):
    """(time, 1-based failure index) at which the fracture first links hole and outlet, or
    (None, None). The pre-crack alone linking them gives (0.0, 0)."""
    uf = UnionFind(source_vertices(sample), outlet_vertices(sample, outlet))
    e = sample["edges"]
    done = any(uf.source[i] and uf.outlet[i] for i in range(len(uf.parent)))
    for a, b in e[sample["precracked"] != 0]:
        done = uf.union(int(a), int(b)) or done
    if done:
        return 0.0, 0
    lookup = edge_of_bond(sample)
    for k, (bond, t) in enumerate(zip(failures["bond"], failures["time"]), start=1):
        i = lookup.get(int(bond))
        if i is not None and uf.union(int(e[i, 0]), int(e[i, 1])):
            return float(t), k
    return None, None


def _num(x):
    x = float(x)
    return x if math.isfinite(x) else None


def threshold_stats(sample):
    th = sample["threshold"]
    th = th[(sample["bond"] >= 0) & np.isfinite(th)]
    if th.size == 0:
        return {"count": 0, "mean": None, "std": None, "min": None, "max": None, "h_s": None}
    mean, std = float(th.mean()), float(th.std())
    return {"count": int(th.size), "mean": mean, "std": std, "min": float(th.min()),
            "max": float(th.max()), "h_s": std / mean if mean != 0 else None}


def summarize(failures, sample, outlet="x_high"):
    mode = failures["mode"]
    total = int(mode.size)
    tensile, shear = int((mode == TENSILE).sum()), int((mode == SHEAR).sum())
    lookup = edge_of_bond(sample)
    unmatched = sum(1 for b in failures["bond"] if int(b) not in lookup)
    t_break, k_break = breakthrough(sample, failures, outlet)
    broken = broken_edges(sample, failures)
    broken_len = float(edge_lengths(sample, broken).sum()) if broken.size else 0.0
    pre_len = float(edge_lengths(sample, sample["precracked"] != 0).sum())
    a = sample["attrs"]
    stats = {k: (_num(a[k]) if k == "min_angle_deg" else int(a[k])) if k in a else None
             for k in ("elements", "interior_edges", "boundary_edges", "min_angle_deg")}
    stats["threshold"] = threshold_stats(sample)
    times = failures["time"]
    return {
        "failures": {
            "total": total, "tensile": tensile, "shear": shear,
            "shear_fraction": shear / total if total else None,
            "first_break_time": float(times[0]) if total else None,
            "last_break_time": float(times[-1]) if total else None,
            "unmatched_bonds": int(unmatched),
        },
        "breakthrough_time": t_break,
        "breakthrough_failure": k_break,
        "outlet": outlet,
        "sample": stats,
        "fracture_length": {"total": broken_len + pre_len, "broken": broken_len,
                            "precracked": pre_len},
    }


def summarize_dir(out_dir, outlet="x_high"):
    failures = load_failures(os.path.join(out_dir, "failures.h5"))
    sample = load_sample(os.path.join(out_dir, "sample.h5"))
    return summarize(failures, sample, outlet)


def update_summary(out_dir, fracture):
    """Merges `fracture` as key "fracture" into OUT/summary.json, keeping the other keys."""
    path = os.path.join(out_dir, "summary.json")
    doc = {}
    if os.path.exists(path):
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            _fail(path, f"malformed ({e})")
        if not isinstance(doc, dict):
            _fail(path, "malformed: not a JSON object")
    doc["fracture"] = fracture
    write_atomic(path, json.dumps(doc, indent=2) + "\n")
    return path


def write_atomic(path, text):
    """Writes text to a temporary file beside path, then renames it into place."""
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".part",
                               dir=os.path.dirname(path) or ".")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def doc_parser(doc):
    """An argument parser whose description and epilog are a tool's module docstring."""
    return argparse.ArgumentParser(description=doc.split("\n")[0],
                                   formatter_class=argparse.RawDescriptionHelpFormatter,
                                   epilog=doc.split("\n", 2)[2])


def main(argv=None):
    p = doc_parser(__doc__)
    p.add_argument("out", metavar="OUT", help="run directory")
    p.add_argument("--outlet", choices=OUTLETS, default="x_high")
    p.add_argument("--update-summary", action="store_true")
    args = p.parse_args(argv)
    try:
        s = summarize_dir(args.out, args.outlet)
        if args.update_summary:
            update_summary(args.out, s)
    except InputError as e:
        print(f"fracture_summary: {e}", file=sys.stderr)
        return 2
    print(json.dumps(s, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
