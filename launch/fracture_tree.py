"""The fracture as a tree and its topological indices (seed appendix A, eqs. 20, A1-A4).

A fracture graph is an undirected networkx graph whose edges carry a 'length' (m). From it:

1. tree_from_graph: the shortest-path tree (by length, ties by node order) of the base's
   component, directed away from the base. Each edge that closes a cycle is left out (it is
   counted in `cycles_cut`); the two ends it joined stay in the tree by their shorter paths.
2. branch_tree: chains of vertices with one child are merged into one branch (their lengths
   summed); a vertex with k > 2 children is resolved into a balanced cascade of k - 1 binary
   vertices joined by zero-length edges (the seed's trees have outdegree 0, 1 or 2 only, A1);
   if the base has more or fewer than one child, a virtual zero-length trunk leads to it.
3. subdivide: every branch longer than the mean branch length (over branches of nonzero
   length) becomes n = floor(L / mean + 1/2) edges joined by outdegree-1 vertices (A, edge d).
4. indices: depth l = edges from the base; v0 = tips (outdegree 0), v1 = vertices other than
   the base with outdegree 1; b = sum(l, tips) / v0 (A2), b_m = (sum(l, tips) + sum(l, v1
   vertices)) / v0 (A4); q of A2, and q_m of A3 with the erratum b_m_min = log2(v0 + v1/2) + 1
   (depth counts the trunk edge). q and q_m are None when their denominator vanishes: one
   branch, or two tips and no outdegree-1 vertex (herringbone and dichotomous coincide).
"""
import math

import networkx as nx


def tree_from_graph(g, base):
    """(DiGraph directed away from base over base's component, cycles_cut)."""
    if base not in g:
        return nx.DiGraph(), 0
    comp = g.subgraph(nx.node_connected_component(g, base))
    # Dijkstra with a deterministic tie-break: (distance, node order) in a heap.
    order = {n: i for i, n in enumerate(sorted(comp.nodes, key=repr))}
    dist, parent = nx.single_source_dijkstra_path_length(comp, base, weight="length"), {}
    for n in sorted(comp.nodes, key=lambda n: (dist[n], order[n])):
        if n == base:
            continue
        best = min((m for m in comp.neighbors(n)
                    if math.isclose(dist[m] + comp.edges[m, n]["length"], dist[n],
                                    rel_tol=1e-12, abs_tol=1e-15) and m != n),
                   key=lambda m: (dist[m], order[m]))
        parent[n] = best
    t = nx.DiGraph()
    t.add_node(base)
    for n, p in parent.items():
        t.add_edge(p, n, length=comp.edges[p, n]["length"])
    cycles_cut = comp.number_of_edges() - t.number_of_edges()
    return t, cycles_cut


def _children(t, n):
    return sorted(t.successors(n), key=repr)


def branch_tree(t, base):
    """The tree of branches of t (see module doc); nodes are t's branching vertices and tips
    plus ('split', ...) and ('root',) nodes the construction adds. Returns (tree, root)."""
    out = nx.DiGraph()
    root = base
    if t.out_degree(base) != 1:
        root = ("root",)
        out.add_edge(root, base, length=0.0, virtual=True)
    out.add_node(base)

    def follow(start, first):
        """End vertex and length of the chain from start through first."""
        length, cur = t.edges[start, first]["length"], first
        while t.out_degree(cur) == 1:
            (nxt,) = t.successors(cur)
            length += t.edges[cur, nxt]["length"]
            cur = nxt
        return cur, length

    stack = [base]
    while stack:
        n = stack.pop()
        kids = [follow(n, c) for c in _children(t, n)]
        _attach(out, n, kids)
        stack.extend(end for end, _ in kids)
    return out, root


def _attach(out, n, kids):
    """Hangs the branches kids = [(end, length)] below n, binary: more than two children go
    through a balanced cascade of zero-length split edges."""
    if len(kids) <= 2:
        for end, length in kids:
            out.add_edge(n, end, length=length, virtual=False)
        return
    half = (len(kids) + 1) // 2
    for part, tag in ((kids[:half], 0), (kids[half:], 1)):
        if len(part) == 1:
            out.add_edge(n, part[0][0], length=part[0][1], virtual=False)
            continue
        s = ("split", n, tag, len(part))
        out.add_edge(n, s, length=0.0, virtual=True)
        _attach(out, s, part)


def mean_branch_length(bt):
    lengths = [d["length"] for _, _, d in bt.edges(data=True) if not d["virtual"]]
    lengths = [x for x in lengths if x > 0]
    return sum(lengths) / len(lengths) if lengths else 0.0


def subdivide(bt):
    """Copy of bt with each branch longer than the mean split into n = round(L / mean)
    edges (half up) joined by outdegree-1 ('mid', ...) vertices."""
    mean = mean_branch_length(bt)
    out = nx.DiGraph()
    out.add_nodes_from(bt.nodes)
    for a, b, d in sorted(bt.edges(data=True), key=lambda e: (repr(e[0]), repr(e[1]))):
        n = 1
        if not d["virtual"] and mean > 0 and d["length"] > mean:
            n = max(1, math.floor(d["length"] / mean + 0.5))
        prev = a
        for k in range(1, n):
            mid = ("mid", a, b, k)
            out.add_edge(prev, mid, length=d["length"] / n, virtual=False)
            prev = mid
        out.add_edge(prev, b, length=d["length"] / n, virtual=d["virtual"])
    return out


def indices(tree, root):
    """Topological indices of a rooted tree whose vertices have outdegree 0, 1 or 2."""
    if tree.number_of_edges() == 0:
        return {"v0": 0, "v1": 0, "edges": 0, "b": None, "b_m": None, "q": None, "q_m": None,
                "depth_max": 0}
    depth = nx.single_source_shortest_path_length(tree, root)
    bad = [n for n in tree if tree.out_degree(n) > 2]
    if bad:
        raise ValueError(f"vertex {bad[0]!r} has outdegree {tree.out_degree(bad[0])} > 2")
    tips = [n for n in tree if tree.out_degree(n) == 0]
    unary = [n for n in tree if tree.out_degree(n) == 1 and n != root]
    v0, v1 = len(tips), len(unary)
    s0 = sum(depth[n] for n in tips)
    s1 = sum(depth[n] for n in unary)
    b, b_m = s0 / v0, (s0 + s1) / v0
    log_v0 = math.log2(v0)
    q_den = (v0 + 1) / 2 - 1 / v0 - log_v0
    q = (b - 1 - log_v0) / q_den if q_den > 1e-12 else None
    b_min = math.log2(v0 + 0.5 * v1) + 1
    b_max = (v0 + 1) / 2 + 1 - 1 / v0 + v1 + (v1 + 1) * v1 / (2 * v0)
    q_m = (b_m - b_min) / (b_max - b_min) if b_max - b_min > 1e-12 else None
    return {"v0": v0, "v1": v1, "edges": tree.number_of_edges(), "b": b, "b_m": b_m, "q": q,
            "q_m": q_m, "depth_max": max(depth.values())}


def analyse(g, base):
    """Everything above for the fracture graph g grown from base: indices of the subdivided
    branch tree plus the counts a report needs."""
    t, cycles_cut = tree_from_graph(g, base)
    if t.number_of_edges() == 0:
        res = indices(nx.DiGraph(), base)
        res.update(branches=0, mean_branch_length=None, cycles_cut=cycles_cut, base_cracks=0)
        return res, t, nx.DiGraph(), base
    bt, root = branch_tree(t, base)
    st = subdivide(bt)
    res = indices(st, root)
    res.update(branches=sum(1 for *_, d in bt.edges(data=True) if not d["virtual"]),
               mean_branch_length=mean_branch_length(bt), cycles_cut=cycles_cut,
               base_cracks=t.out_degree(base))
    return res, t, st, root
