#!/usr/bin/python3
"""Fracture analysis of a run: the fracture tree, q_m (seed eq. 20, appendix A), failure modes.

usage: /usr/bin/python3 launch/fracture_analysis.py OUT [--until T] [--outlet SIDE] [--no-plot]

  OUT            run directory holding failures.h5 (coupler) and sample.h5 (the sample mesh)
  --until T      analyse the fracture as it was at time T (s; default: the end of the run)
  --outlet SIDE  outlet side for the breakthrough time (x_high default, x_low, y_high, y_low)
  --no-plot      skip OUT/plots/fracture_tree.png

Writes OUT/fracture_analysis.json and OUT/fracture_analysis.csv (a header and one row; both
written to a temporary file, then renamed) and prints the JSON. Exit status 2, with a one-line
message naming the file, when an input is missing or malformed.

The fracture graph: nodes are mesh vertices, edges the mesh edges whose bond broke (by T) and
the pre-cracked edges (the fracture grows from the pre-crack, so it is the trunk), each with
its length. The hole's rim vertices are one node, the base: every crack that reaches the
hole starts there. Without a hole the base is the mesh vertex nearest the pre-crack's start,
and without either, the broken edge's vertex nearest the first break.
- Main fracture: the connected component holding the base. Isolated cracks: the other
  components (each counted once, whatever its size).
- Tree, branches, q and q_m: launch/fracture_tree.py (shortest-path tree from the base, cycles
  cut and counted, chains merged into branches, vertices with more than two children resolved
  into a balanced binary cascade, branches longer than the mean branch length split into
  n = round(L / mean) edges). q and q_m are null where they are undefined: no fracture, one
  branch, or two tips and no outdegree-1 vertex (herringbone and dichotomous coincide).
- Modes: failures.h5 `mode` (tensile 0, shear 1, seed: shear when eps_t > eps_n), by T.

Keys: q_m, q, b_m, v0, v1, tree_edges, depth_max, branches, mean_branch_length (m),
cycles_cut, base_cracks (cracks leaving the base: more than two are resolved as a balanced,
i.e. dichotomous, cascade, so several cracks radiating from the hole lower q_m),
isolated_cracks, fracture_length {total, main, isolated} (m), failures {total, tensile, shear,
shear_fraction}, first_break_time, breakthrough_time (s, null if none), until.
"""
import csv
import io
import json
import math
import os
import sys

import networkx as nx
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fracture_summary as fs  # noqa: E402
import fracture_tree as ft  # noqa: E402

BASE = "hole"
CSV_KEYS = ("q_m", "q", "b_m", "v0", "v1", "tree_edges", "depth_max", "branches",
            "mean_branch_length", "cycles_cut", "base_cracks", "isolated_cracks", "length_total",
            "length_main",
            "failures", "tensile", "shear", "shear_fraction", "first_break_time",
            "breakthrough_time", "until")


def failures_until(failures, until):
    keep = failures["time"] <= until
    return {k: v[keep] for k, v in failures.items()}


def fracture_graph(sample, failures):
    """(graph over mesh vertices with the hole's rim as node BASE, base node)."""
    v, e = sample["vertices"], sample["edges"]
    rim = np.zeros(len(v), dtype=bool)
    hole = fs.hole_of(sample)
    if hole is not None:
        centre, radius = hole
        d = np.hypot(v[:, 0] - centre[0], v[:, 1] - centre[1])
        rim = d <= radius * (1 + 1e-3)  # a crack end may sit a mesher tolerance off the rim
    node = [BASE if rim[i] else int(i) for i in range(len(v))]
    g = nx.Graph()
    edges = list(np.flatnonzero(sample["precracked"] != 0)) + list(
        fs.broken_edges(sample, failures))
    for i in edges:
        a, b = node[e[i, 0]], node[e[i, 1]]
        if a == b:
            continue  # an edge between two rim vertices lies along the hole
        length = float(np.hypot(*(v[e[i, 0]] - v[e[i, 1]])))
        if g.has_edge(a, b):  # two rim vertices joined to the same vertex: one way out
            d = g.edges[a, b]
            d["length"] = min(d["length"], length)
            d["mesh_edges"].append(int(i))
            d["mesh_length"] += length
        else:
            g.add_edge(a, b, length=length, mesh_edges=[int(i)], mesh_length=length)
    if hole is not None:
        return g, BASE
    return g, _base_without_hole(sample, failures, g)


def _base_without_hole(sample, failures, g):
    v = sample["vertices"]
    if "crack" in sample["attrs"]:
        start = np.asarray(sample["attrs"]["crack"], float)[:2]
    elif failures["time"].size:
        start = np.asarray(failures["position"][0][:2], float)
    else:
        return None
    nodes = sorted(n for n in g.nodes)
    if not nodes:
        return None
    return min(nodes, key=lambda n: (float(np.hypot(*(v[n] - start))), n))


def _length(g):
    """Total length of the mesh edges in g (parallel edges at the hole all count)."""
    return float(sum(d["mesh_length"] for *_, d in g.edges(data=True)))


def analyse(sample, failures, until=math.inf, outlet="x_high"):
    """(result dict, parts: graph, tree (mesh-level), branch_tree (subdivided), root, base)."""
    f = failures_until(failures, until)
    g, base = fracture_graph(sample, f)
    res, tree, st, root = ft.analyse(g, base)  # no base: nothing is in its component
    main = nx.node_connected_component(g, base) if base in g else set()
    others = [c for c in nx.connected_components(g) if base not in c]
    total = int(f["mode"].size)
    shear = int((f["mode"] == fs.SHEAR).sum())
    t_bt, _ = fs.breakthrough(sample, f, outlet)
    out = {
        "q_m": res["q_m"], "q": res["q"], "b_m": res["b_m"], "v0": res["v0"], "v1": res["v1"],
        "tree_edges": res["edges"], "depth_max": res["depth_max"], "branches": res["branches"],
        "mean_branch_length": res["mean_branch_length"], "cycles_cut": res["cycles_cut"],
        "base_cracks": res["base_cracks"],
        "isolated_cracks": len(others),
        "fracture_length": {"total": _length(g), "main": _length(g.subgraph(main)),
                            "isolated": sum(_length(g.subgraph(c)) for c in others)},
        "failures": {"total": total, "tensile": total - shear, "shear": shear,
                     "shear_fraction": shear / total if total else None},
        "first_break_time": float(f["time"][0]) if total else None,
        "breakthrough_time": t_bt,
        "until": None if math.isinf(until) else until,
    }
    return out, {"graph": g, "tree": tree, "branch_tree": st, "root": root, "base": base}


def csv_row(res):
    flat = dict(res)
    flat.update(length_total=res["fracture_length"]["total"],
                length_main=res["fracture_length"]["main"], failures=res["failures"]["total"],
                tensile=res["failures"]["tensile"], shear=res["failures"]["shear"],
                shear_fraction=res["failures"]["shear_fraction"])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_KEYS)
    w.writerow(["" if flat[k] is None else flat[k] for k in CSV_KEYS])
    return buf.getvalue()


def main(argv=None):
    p = fs.doc_parser(__doc__)
    p.add_argument("out", metavar="OUT", help="run directory")
    p.add_argument("--until", type=float, default=math.inf)
    p.add_argument("--outlet", choices=fs.OUTLETS, default="x_high")
    p.add_argument("--no-plot", action="store_true")
    args = p.parse_args(argv)
    try:
        failures = fs.load_failures(os.path.join(args.out, "failures.h5"))
        sample = fs.load_sample(os.path.join(args.out, "sample.h5"))
    except fs.InputError as e:
        print(f"fracture_analysis: {e}", file=sys.stderr)
        return 2
    res, parts = analyse(sample, failures, args.until, args.outlet)
    text = json.dumps(res, indent=2) + "\n"
    fs.write_atomic(os.path.join(args.out, "fracture_analysis.json"), text)
    fs.write_atomic(os.path.join(args.out, "fracture_analysis.csv"), csv_row(res))
    if not args.no_plot:
        import plot_fracture_tree  # matplotlib only when drawing
        plot_fracture_tree.draw(args.out, sample, failures_until(failures, args.until), parts,
                                res)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
