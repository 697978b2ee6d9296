#!/usr/bin/python3
"""Tests of launch/fracture_tree.py (seed appendix A) on hand-built trees and of
launch/fracture_analysis.py on a small synthetic run.

References: Oppelt et al. (2001) / seed eq. A2 define q = 1 for herringbone and q = 0 for
dichotomous binary trees; the seed states q_m in [0, 1] for every tree and q_m = q for binary
trees (with the erratum b_m_min = log2(v0 + v1/2) + 1, DESIGN.md). The two structures of seed
fig. A2 (q_m 0.93 and 0.23) cannot be reconstructed: the text gives no vertex counts or
depths, only the picture, which is not in the stored paper.
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

import networkx as nx

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAUNCH = os.path.join(ROOT, "launch")
sys.path.insert(0, LAUNCH)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fracture_tree as ft  # noqa: E402
import test_fracture_summary as tfs  # noqa: E402  (its synthetic run builder)


def rooted(edges):
    t = nx.DiGraph()
    t.add_edges_from(edges)
    return t


def herringbone(v0):
    """Trunk 0-1, then a main axis 1-2-...; each axis vertex has one lateral tip."""
    edges, axis, nxt = [(0, 1)], 1, 2
    for _ in range(v0 - 2):
        edges += [(axis, nxt), (axis, nxt + 1)]  # lateral tip nxt, axis goes on to nxt + 1
        axis, nxt = nxt + 1, nxt + 2
    edges += [(axis, nxt), (axis, nxt + 1)]
    return rooted(edges)


def dichotomous(levels):
    """Trunk, then a full binary tree with 2**levels tips."""
    edges, frontier, nxt = [(0, 1)], [1], 2
    for _ in range(levels):
        new = []
        for n in frontier:
            edges += [(n, nxt), (n, nxt + 1)]
            new += [nxt, nxt + 1]
            nxt += 2
        frontier = new
    return rooted(edges)


def random_tree(rng, unary=True, max_tips=40):
    """A random rooted tree with a trunk and outdegrees 0, 1 (if unary) or 2."""
    t, nxt, frontier = rooted([(0, 1)]), 2, [1]
    target = rng.randint(1, max_tips)
    while frontier:
        n = frontier.pop(rng.randrange(len(frontier)))
        tips_now = sum(1 for m in t if t.out_degree(m) == 0)
        k = rng.choice((0, 1, 2, 2) if unary else (0, 2)) if tips_now < target else 0
        for _ in range(k):
            t.add_edge(n, nxt)
            frontier.append(nxt)
            nxt += 1
    return t


class Indices(unittest.TestCase):
    def test_herringbone_is_one(self):
        for v0 in range(3, 30):
            r = ft.indices(herringbone(v0), 0)
            self.assertEqual((r["v0"], r["v1"]), (v0, 0))
            self.assertEqual(r["edges"], 2 * v0 - 1)  # eq. A1
            self.assertAlmostEqual(r["q_m"], 1.0, places=12)
            self.assertAlmostEqual(r["q"], 1.0, places=12)

    def test_dichotomous_is_zero(self):
        for levels in range(2, 8):  # with 2 tips herringbone and dichotomous coincide
            r = ft.indices(dichotomous(levels), 0)
            self.assertEqual(r["v0"], 2 ** levels)
            self.assertAlmostEqual(r["q_m"], 0.0, places=12)
            self.assertAlmostEqual(r["q"], 0.0, places=12)

    def test_qm_recovers_q_for_binary_trees(self):
        rng = random.Random(1)
        checked = 0
        for _ in range(500):
            r = ft.indices(random_tree(rng, unary=False), 0)
            if r["q"] is None:
                continue
            self.assertEqual(r["v1"], 0)
            self.assertAlmostEqual(r["q_m"], r["q"], places=12)
            checked += 1
        self.assertGreater(checked, 100)

    def test_qm_in_unit_interval_for_nonbinary_trees(self):
        rng = random.Random(2)
        outside_q = 0
        for _ in range(3000):
            r = ft.indices(random_tree(rng), 0)
            if r["q_m"] is None:
                continue
            self.assertGreaterEqual(r["q_m"], -1e-12, r)
            self.assertLessEqual(r["q_m"], 1 + 1e-12, r)
            self.assertEqual(r["edges"], 2 * r["v0"] - 1 + r["v1"])  # eq. A1
            outside_q += r["q"] is not None and not -1e-12 <= r["q"] <= 1 + 1e-12
        self.assertGreater(outside_q, 0)  # q alone leaves [0, 1] (why q_m exists)

    def test_chain_with_unary_vertices_is_herringbone(self):
        # A single branch split into 4 edges: v0 = 1, v1 = 3; b_m reaches b_m_max.
        r = ft.indices(rooted([(0, 1), (1, 2), (2, 3), (3, 4)]), 0)
        self.assertEqual((r["v0"], r["v1"]), (1, 3))
        self.assertAlmostEqual(r["q_m"], 1.0, places=12)

    def test_single_edge_has_no_index(self):
        r = ft.indices(rooted([(0, 1)]), 0)
        self.assertIsNone(r["q_m"])
        self.assertIsNone(r["q"])

    def test_outdegree_three_is_refused(self):
        with self.assertRaises(ValueError):
            ft.indices(rooted([(0, 1), (1, 2), (1, 3), (1, 4)]), 0)


def graph(edges):
    g = nx.Graph()
    for a, b, length in edges:
        g.add_edge(a, b, length=length)
    return g


class FromGraph(unittest.TestCase):
    def test_chain_merges_into_one_branch(self):
        g = graph([("B", 1, 1.0), (1, 2, 1.0), (2, 3, 1.0), (3, 4, 1.0), (3, 5, 1.0)])
        res, *_ = ft.analyse(g, "B")
        # Branches: trunk B-3 (length 3) and two tips (1 each); mean 5/3: the trunk splits
        # into round(3 / (5/3)) = 2 edges, so v1 = 1.
        self.assertEqual(res["branches"], 3)
        self.assertAlmostEqual(res["mean_branch_length"], 5 / 3)
        self.assertEqual((res["v0"], res["v1"]), (2, 1))
        # Depths: unary vertex 1, branch vertex 2, tips 3 and 3: b_m = (6 + 1) / 2.
        self.assertAlmostEqual(res["b_m"], 3.5)
        # b_m_max = (2 + 1) / 2 + 1 - 1/2 + 1 + 2 * 1 / 4 = 3.5: the unary vertex sits on the
        # trunk, the herringbone extreme.
        self.assertAlmostEqual(res["q_m"], 1.0)

    def test_cycle_is_cut_and_counted(self):
        # B-1, then a triangle 1-2-3: the tree keeps 1-2 and 1-3, cuts 2-3.
        g = graph([("B", 1, 1.0), (1, 2, 1.0), (1, 3, 1.0), (2, 3, 1.0)])
        res, t, *_ = ft.analyse(g, "B")
        self.assertEqual(res["cycles_cut"], 1)
        self.assertFalse(t.has_edge(2, 3) or t.has_edge(3, 2))
        self.assertEqual((res["v0"], res["v1"]), (2, 0))
        self.assertIsNone(res["q_m"])  # two tips: herringbone and dichotomous coincide

    def test_polytomy_resolves_to_balanced_binary(self):
        # Four equal branches leave one vertex: two binary splits below it, all tips at
        # depth 3 (trunk, split, tip): the dichotomous tree of 4 tips.
        g = graph([("B", 1, 1.0)] + [(1, k, 1.0) for k in (2, 3, 4, 5)])
        res, _, st, root = ft.analyse(g, "B")
        self.assertEqual(res["branches"], 5)
        self.assertEqual(res["v0"], 4)
        self.assertEqual(res["v1"], 0)
        self.assertAlmostEqual(res["q_m"], 0.0)
        self.assertTrue(all(st.out_degree(n) <= 2 for n in st))

    def test_base_with_two_cracks_gets_a_virtual_trunk(self):
        g = graph([("B", 1, 1.0), ("B", 2, 1.0), ("B", 3, 1.0)])
        res, _, st, root = ft.analyse(g, "B")
        self.assertEqual(root, ("root",))
        self.assertEqual(st.out_degree(root), 1)
        self.assertEqual((res["v0"], res["v1"]), (3, 0))
        self.assertAlmostEqual(res["q_m"], 1.0)  # the one binary shape of 3 tips

    def test_base_not_in_graph(self):
        res, *_ = ft.analyse(graph([(1, 2, 1.0)]), "B")
        self.assertIsNone(res["q_m"])
        self.assertEqual(res["branches"], 0)


class AnalysisTool(unittest.TestCase):
    """fracture_analysis.py on the 4 x 3 grid run of test_fracture_summary (hole at vertex
    (0, 1), outlet x = 3, path = the middle row's three edges)."""

    def analyse(self, d, *args):
        p = subprocess.run([sys.executable, os.path.join(LAUNCH, "fracture_analysis.py"), d,
                            *args], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_run_directory(self):
        with tempfile.TemporaryDirectory() as d:
            run = tfs.Run(d)
            # path[0] from the hole, path[2] alone (isolated until path[1] joins it), then the
            # diagonal (1, 0)-(2, 1) branches off at (2, 1).
            run.failures([(1e-3, run.path[0], 0), (2e-3, run.path[2], 1),
                          (3e-3, run.path[1], 0), (4e-3, run.other, 1)])
            early = self.analyse(d, "--until", "2.5e-3", "--no-plot")
            self.assertEqual(early["failures"]["total"], 2)
            self.assertEqual(early["isolated_cracks"], 1)
            self.assertAlmostEqual(early["fracture_length"]["main"], 1.0)
            self.assertAlmostEqual(early["fracture_length"]["isolated"], 1.0)
            self.assertIsNone(early["breakthrough_time"])
            self.assertIsNone(early["q_m"])  # one branch: no branching
            res = self.analyse(d)
            with open(os.path.join(d, "fracture_analysis.json")) as f:
                self.assertEqual(json.load(f), res)
            self.assertEqual(res["failures"], {"total": 4, "tensile": 2, "shear": 2,
                                               "shear_fraction": 0.5})
            self.assertEqual(res["isolated_cracks"], 0)
            self.assertAlmostEqual(res["fracture_length"]["main"], 3.0 + math.sqrt(2))
            self.assertAlmostEqual(res["breakthrough_time"], 3e-3)
            self.assertAlmostEqual(res["first_break_time"], 1e-3)
            # Trunk hole-(2, 1) (length 2, not split: round(2 / 1.47) = 1), tips to (3, 1) and
            # (1, 0): two tips, where q_m is undefined.
            self.assertEqual((res["branches"], res["v0"], res["v1"]), (3, 2, 0))
            self.assertAlmostEqual(res["mean_branch_length"], (3 + math.sqrt(2)) / 3)
            self.assertIsNone(res["q_m"])
            self.assertTrue(os.path.isfile(os.path.join(d, "plots", "fracture_tree.png")))
            with open(os.path.join(d, "fracture_analysis.csv")) as f:
                head, row = f.read().splitlines()
            self.assertEqual(len(head.split(",")), len(row.split(",")))

    def test_missing_input_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            p = subprocess.run([sys.executable, os.path.join(LAUNCH, "fracture_analysis.py"),
                                d], capture_output=True, text=True)
            self.assertEqual(p.returncode, 2)
            self.assertIn("failures.h5", p.stderr)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1)


if __name__ == "__main__":
    unittest.main()
