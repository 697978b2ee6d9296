"""Picture of an extracted fracture tree (fracture_analysis.py): OUT/plots/fracture_tree.png.

Left: the sample's triangles (undeformed) and the broken bonds, tensile red, shear blue,
pre-cracked black: the main fracture's tree edges (launch/fracture_tree.py) bold, its edges cut
from cycles dotted, isolated cracks faint. Right: the subdivided branch tree as a dendrogram
(depth downwards), the tree q_m is computed on.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

import fracture_summary as fs  # noqa: E402


def _segments(sample, g, a, b):
    v, e = sample["vertices"], sample["edges"]
    return [v[e[i]] for i in g.edges[a, b]["mesh_edges"]]


def _draw_sample(ax, sample, failures, parts):
    v, tri = sample["vertices"], sample["triangles"]
    ax.add_collection(PolyCollection(v[tri], facecolor="0.93", edgecolor="0.8", lw=0.3))
    g, tree, base = parts["graph"], parts["tree"], parts["base"]
    main = nx.node_connected_component(g, base) if base in g else set()
    in_tree = {frozenset(e) for e in tree.edges}
    lookup = fs.edge_of_bond(sample)
    mode = {lookup[int(b)]: int(m) for b, m in zip(failures["bond"], failures["mode"])
            if int(b) in lookup}
    colour = {fs.TENSILE: "tab:red", fs.SHEAR: "tab:blue"}
    for a, b, d in g.edges(data=True):
        for i, seg in zip(d["mesh_edges"], _segments(sample, g, a, b)):
            c = colour.get(mode.get(i), "k")  # pre-cracked edges in black
            if a not in main:
                ax.plot(seg[:, 0], seg[:, 1], color=c, lw=1.0, alpha=0.45)
            elif frozenset((a, b)) in in_tree:
                ax.plot(seg[:, 0], seg[:, 1], color=c, lw=2.2)
            else:
                ax.plot(seg[:, 0], seg[:, 1], color=c, lw=1.2, ls=":")
    hole = fs.hole_of(sample)
    if hole is not None:
        ax.add_patch(plt.Circle(hole[0], hole[1], fill=False, color="k", lw=1.2))
    elif base is not None:
        ax.plot(*v[base], "k*", ms=10)
    lo, hi = v.min(axis=0), v.max(axis=0)
    pad = 0.03 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _dendrogram(ax, st, root):
    """Tips spread evenly along x in depth-first order; a vertex sits above its tips' mean."""
    if root is None or root not in st or st.number_of_edges() == 0:
        ax.text(0.5, 0.5, "no branching fracture", ha="center", transform=ax.transAxes)
        ax.set_axis_off()
        return
    x, depth, next_tip = {}, {root: 0}, [0]

    def place(n):
        kids = sorted(st.successors(n), key=repr)
        for k in kids:
            depth[k] = depth[n] + 1
            place(k)
        if kids:
            x[n] = float(np.mean([x[k] for k in kids]))
        else:
            x[n] = float(next_tip[0])
            next_tip[0] += 1

    place(root)
    segs = [((x[a], -depth[a]), (x[b], -depth[b])) for a, b in st.edges]
    virtual = [d.get("virtual", False) for *_, d in st.edges(data=True)]
    ax.add_collection(LineCollection(segs, colors=["0.6" if v else "k" for v in virtual],
                                     linestyles=["--" if v else "-" for v in virtual]))
    tips = [n for n in st if st.out_degree(n) == 0]
    unary = [n for n in st if st.out_degree(n) == 1 and n != root]
    ax.plot([x[n] for n in tips], [-depth[n] for n in tips], "o", color="tab:green",
            ms=4, label=f"tips v0 = {len(tips)}")
    ax.plot([x[n] for n in unary], [-depth[n] for n in unary], "s", color="tab:orange",
            ms=4, label=f"outdegree 1, v1 = {len(unary)}")
    ax.plot([x[root]], [0], "k^", ms=7, label="base")
    ax.set_xlim(-1, max(next_tip[0], 1))
    ax.set_ylim(-max(depth.values()) - 0.5, 0.5)
    ax.set_xticks([])
    ax.set_ylabel("- topological depth")
    ax.legend(fontsize=8, loc="upper right")


def draw(out_dir, sample, failures, parts, res):
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20000))  # deep subdivided trees
    plots = os.path.join(out_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [3, 2]})
    _draw_sample(a1, sample, failures, parts)
    f = res["failures"]
    a1.set_title(f"fracture: {f['total']} broken bonds ({f['tensile']} tensile, "
                 f"{f['shear']} shear), {res['isolated_cracks']} isolated cracks", fontsize=9)
    _dendrogram(a2, parts["branch_tree"], parts["root"])
    qm = "n/a" if res["q_m"] is None else f"{res['q_m']:.3f}"
    a2.set_title(f"q_m = {qm}, {res['branches']} branches, b_m = "
                 f"{'n/a' if res['b_m'] is None else format(res['b_m'], '.3g')}", fontsize=9)
    fig.tight_layout()
    path = os.path.join(plots, "fracture_tree.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
