#!/usr/bin/python3
"""Tests of launch/fracture_summary.py and launch/plot_hydrofrac.py on small synthetic runs.

The sample is a 4 x 3 grid of vertices (x = 0..3, y = 0..2, 1 m apart) split into 12
triangles; the hole (centre (-1, 1), radius 1) touches only vertex (0, 1); the outlet is x = 3.
The middle row y = 1 holds the three interior edges of the path hole -> outlet.
"""
import contextlib
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAUNCH = os.path.join(ROOT, "launch")
sys.path.insert(0, LAUNCH)
import fracture_summary as fs  # noqa: E402

NX, NY = 4, 3
BOND_OFFSET = 100  # bond ids differ from edge indices


def vid(i, j):
    return j * NX + i


def build_mesh():
    v = np.array([[i, j] for j in range(NY) for i in range(NX)], float)
    tris = []
    for j in range(NY - 1):
        for i in range(NX - 1):
            tris.append([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)])
            tris.append([vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)])
    tris = np.array(tris, np.int32)
    owners = {}
    for t, tri in enumerate(tris):
        for a in range(3):
            key = tuple(sorted((int(tri[a]), int(tri[(a + 1) % 3]))))
            owners.setdefault(key, []).append(t)
    edges = np.array(sorted(owners), np.int32)
    et = np.array([owners[tuple(e)] + [-1] * (2 - len(owners[tuple(e)])) for e in edges],
                  np.int32)
    return v, tris, edges, et


def edge_index(edges, a, b):
    key = sorted((a, b))
    return int(np.flatnonzero((edges[:, 0] == key[0]) & (edges[:, 1] == key[1]))[0])


def write_sample(path, precracked_edges=(), hole=True):
    v, tris, edges, et = build_mesh()
    interior = et[:, 1] >= 0
    bond = np.where(interior, BOND_OFFSET + np.arange(len(edges)), -1).astype(np.int32)
    rng = np.random.default_rng(1)
    threshold = np.where(interior, 0.01 * rng.weibull(5.0, len(edges)), np.nan)
    pre = np.zeros(len(edges), np.int8)
    for e in precracked_edges:
        pre[e] = 1
    centroid = v[tris].mean(axis=1, keepdims=True)
    cores = centroid + 0.8 * (v[tris] - centroid)
    with h5py.File(path, "w") as f:
        f["vertices"] = v
        f["triangles"] = tris
        f["particle"] = np.arange(len(tris), dtype=np.int32)
        f["cores"] = cores
        f["edges"] = edges
        f["edge_triangles"] = et
        f["precracked"] = pre
        f["bond"] = bond
        f["threshold"] = threshold
        a = f.attrs
        a["thickness"], a["z0"], a["radius"] = 0.5, 0.0, 0.05
        if hole:
            a["hole_centre"], a["hole_radius"] = [-1.0, 1.0], 1.0
        a["elements"], a["interior_edges"] = len(tris), int(interior.sum())
        a["boundary_edges"], a["min_angle_deg"] = int((~interior).sum()), 45.0
    return edges, bond, threshold


def write_failures(path, rows):
    """rows: (time, bond, mode), written in the given (possibly unsorted) order."""
    n = len(rows)
    with h5py.File(path, "w") as f:
        f["time"] = np.array([r[0] for r in rows], float)
        f["position"] = np.zeros((n, 3))
        f["eps_n"] = np.zeros(n)
        f["eps_t"] = np.zeros(n)
        f["step"] = np.array([int(r[0] * 10) for r in rows], np.int64)
        f["bond"] = np.array([r[1] for r in rows], np.int64)
        f["particle_a"] = np.zeros(n, np.int64)
        f["particle_b"] = np.ones(n, np.int64)
        f["mode"] = np.array([r[2] for r in rows], np.int64)


class Run:
    """A synthetic run directory."""

    def __init__(self, tmp, precracked=(), hole=True):
        self.dir = tmp
        self.edges, self.bond, self.threshold = build_mesh()[2], None, None
        e = self.edges
        self.path = [edge_index(e, vid(0, 1), vid(1, 1)), edge_index(e, vid(1, 1), vid(2, 1)),
                     edge_index(e, vid(2, 1), vid(3, 1))]
        self.other = edge_index(e, vid(1, 0), vid(2, 1))  # a diagonal off the path
        pre = [self.path[i] for i in precracked]
        _, self.bond, self.threshold = write_sample(os.path.join(tmp, "sample.h5"), pre, hole)

    def bond_of(self, edge):
        return int(self.bond[edge])

    def failures(self, rows):
        write_failures(os.path.join(self.dir, "failures.h5"),
                       [(t, self.bond_of(e), m) for t, e, m in rows])

    def summary(self, outlet="x_high"):
        return fs.summarize_dir(self.dir, outlet)


class FractureSummaryTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def test_breakthrough_at_the_failure_that_completes_the_path(self):
        r = Run(self.tmp)
        p = r.path
        # Unsorted in the file: the tool orders by time. The path completes with failure 4.
        r.failures([(3.0, p[1], 1), (1.0, p[0], 0), (4.0, p[2], 1), (2.0, r.other, 1),
                    (5.0, edge_index(r.edges, vid(0, 0), vid(1, 1)), 0)])
        s = r.summary()
        self.assertEqual(s["breakthrough_time"], 4.0)
        self.assertEqual(s["breakthrough_failure"], 4)
        self.assertEqual(s["failures"]["first_break_time"], 1.0)
        self.assertEqual(s["failures"]["last_break_time"], 5.0)

    def test_no_breakthrough_when_the_path_is_incomplete(self):
        r = Run(self.tmp)
        r.failures([(1.0, r.path[0], 0), (2.0, r.path[1], 0), (3.0, r.other, 1)])
        s = r.summary()
        self.assertIsNone(s["breakthrough_time"])
        self.assertIsNone(s["breakthrough_failure"])

    def test_isolated_crack_touching_only_the_outlet_does_not_count(self):
        r = Run(self.tmp)
        r.failures([(1.0, r.path[1], 0), (2.0, r.path[2], 0), (3.0, r.other, 1)])
        self.assertIsNone(r.summary()["breakthrough_time"])

    def test_wrong_outlet_side_gives_no_breakthrough(self):
        r = Run(self.tmp)
        r.failures([(1.0, e, 0) for e in r.path])
        self.assertEqual(r.summary("x_high")["breakthrough_time"], 1.0)
        self.assertIsNone(r.summary("y_high")["breakthrough_time"])

    def test_precrack_is_part_of_the_fracture(self):
        r = Run(self.tmp, precracked=[0])
        r.failures([(1.0, r.path[1], 0), (2.0, r.path[2], 1)])
        s = r.summary()
        self.assertEqual(s["breakthrough_time"], 2.0)
        self.assertEqual(s["breakthrough_failure"], 2)
        self.assertAlmostEqual(s["fracture_length"]["precracked"], 1.0)
        self.assertAlmostEqual(s["fracture_length"]["broken"], 2.0)
        self.assertAlmostEqual(s["fracture_length"]["total"], 3.0)

    def test_precrack_away_from_the_hole_is_no_source(self):
        r = Run(self.tmp, precracked=[1])
        r.failures([(1.0, r.path[2], 0), (2.0, r.other, 1)])
        s = r.summary()
        self.assertIsNone(s["breakthrough_time"])
        self.assertAlmostEqual(s["fracture_length"]["total"], 2.0 + 2 ** 0.5)

    def test_without_a_hole_the_precrack_is_the_source(self):
        r = Run(self.tmp, precracked=[1], hole=False)
        r.failures([(1.0, r.other, 1), (2.0, r.path[2], 0)])
        self.assertEqual(r.summary()["breakthrough_time"], 2.0)

    def test_precrack_alone_linking_hole_and_outlet(self):
        r = Run(self.tmp, precracked=[0, 1, 2])
        r.failures([(1.0, r.other, 1)])
        s = r.summary()
        self.assertEqual((s["breakthrough_time"], s["breakthrough_failure"]), (0.0, 0))

    def test_counts_by_mode_and_shear_fraction(self):
        r = Run(self.tmp)
        r.failures([(1.0, r.path[0], 0), (2.0, r.path[1], 1), (3.0, r.other, 1),
                    (4.0, r.path[2], 1)])
        f = r.summary()["failures"]
        self.assertEqual((f["total"], f["tensile"], f["shear"]), (4, 1, 3))
        self.assertAlmostEqual(f["shear_fraction"], 0.75)
        self.assertEqual(f["unmatched_bonds"], 0)

    def test_no_failures(self):
        r = Run(self.tmp)
        r.failures([])
        s = r.summary()
        self.assertEqual(s["failures"]["total"], 0)
        self.assertIsNone(s["failures"]["shear_fraction"])
        self.assertIsNone(s["failures"]["first_break_time"])
        self.assertIsNone(s["breakthrough_time"])
        self.assertEqual(s["fracture_length"]["total"], 0.0)

    def test_sample_statistics(self):
        r = Run(self.tmp)
        r.failures([])
        s = r.summary()["sample"]
        th = r.threshold[np.isfinite(r.threshold)]
        self.assertEqual(s["elements"], 12)
        self.assertEqual(s["interior_edges"] + s["boundary_edges"], len(r.edges))
        self.assertEqual(s["threshold"]["count"], th.size)
        self.assertAlmostEqual(s["threshold"]["mean"], th.mean())
        self.assertAlmostEqual(s["threshold"]["h_s"], th.std() / th.mean())
        self.assertAlmostEqual(s["threshold"]["max"], th.max())

    def test_update_summary_keeps_existing_keys(self):
        r = Run(self.tmp)
        r.failures([(1.0, r.path[0], 0)])
        path = os.path.join(self.tmp, "summary.json")
        with open(path, "w") as f:
            json.dump({"status": "ok", "steps": 7, "fracture": {"stale": True}}, f)
        with contextlib.redirect_stdout(io.StringIO()) as printed:
            self.assertEqual(fs.main([self.tmp, "--update-summary"]), 0)
        self.assertEqual(json.loads(printed.getvalue())["failures"]["total"], 1)
        with open(path) as f:
            doc = json.load(f)
        self.assertEqual((doc["status"], doc["steps"]), ("ok", 7))
        self.assertEqual(doc["fracture"]["failures"]["total"], 1)
        self.assertNotIn("stale", doc["fracture"])
        self.assertEqual([n for n in os.listdir(self.tmp) if n.endswith(".part")], [])

    def test_cli_exit_2_naming_the_missing_file(self):
        r = Run(self.tmp)
        r.failures([(1.0, r.path[0], 0)])
        os.remove(os.path.join(self.tmp, "sample.h5"))
        p = subprocess.run([sys.executable, os.path.join(LAUNCH, "fracture_summary.py"),
                            self.tmp], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("sample.h5", p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1)

    def test_cli_exit_2_on_malformed_failures(self):
        r = Run(self.tmp)
        with h5py.File(os.path.join(self.tmp, "failures.h5"), "w") as f:
            f["time"] = np.zeros(2)
        with contextlib.redirect_stderr(io.StringIO()):
            self.assertEqual(fs.main([self.tmp]), 2)
        with open(os.path.join(self.tmp, "failures.h5"), "w") as f:
            f.write("not hdf5")
        with contextlib.redirect_stderr(io.StringIO()) as err:
            self.assertEqual(fs.main([self.tmp]), 2)
        self.assertIn("failures.h5", err.getvalue())
        self.assertIsNotNone(r)


def write_fluid(out, times, nz=2, ny=3, nx=4, h=1.0):
    """Fluid snapshots and their fluid.xdmf, in the layout of lbm_solver/fields.cpp."""
    grids = []
    for n, t in enumerate(times):
        name = f"fluid_{n:06d}.h5"
        u = np.zeros((nz, ny, nx, 3))
        u[..., 0] = np.arange(nx) * (n + 1)
        with h5py.File(os.path.join(out, name), "w") as f:
            f["pressure"] = np.zeros((nz, ny, nx))
            f["velocity"] = u
            f["solid_fraction"] = np.zeros((nz, ny, nx))
        grids.append(
            f'<Grid Name="fluid" GridType="Uniform">\n<Time Value="{t}"/>\n'
            f'<Topology TopologyType="3DCoRectMesh" Dimensions="{nz+1} {ny+1} {nx+1}"/>\n'
            f'<Geometry GeometryType="ORIGIN_DXDYDZ">\n'
            f'<DataItem Dimensions="3" Format="XML">-0.5 -0.5 -0.5</DataItem>\n'
            f'<DataItem Dimensions="3" Format="XML">{h} {h} {h}</DataItem>\n</Geometry>\n'
            f'<Attribute Name="velocity" AttributeType="Vector" Center="Cell">\n'
            f'<DataItem Dimensions="{nz} {ny} {nx} 3" NumberType="Float" Precision="8" '
            f'Format="HDF">{name}:/velocity</DataItem>\n</Attribute>\n</Grid>\n')
    with open(os.path.join(out, "fluid.xdmf"), "w") as f:
        f.write('<?xml version="1.0" ?>\n<Xdmf Version="3.0">\n<Domain>\n'
                '<Grid Name="series" GridType="Collection" CollectionType="Temporal">\n'
                + "".join(grids) + "</Grid>\n</Domain>\n</Xdmf>\n")


def write_probes(out, scale=1.0):
    t = np.linspace(0, 4, 21)
    with h5py.File(os.path.join(out, "probes.h5"), "w") as f:
        f["time"] = t
        f["pressure"] = np.stack([1 + scale * np.sin(t), 0.1 * t], axis=1)
        f["velocity"] = np.zeros((t.size, 2, 3))
        f["position"] = np.zeros((2, 3))
        f["names"] = np.array([b"hole", b"outlet"])


def write_particles(out):
    v, tris, _, _ = build_mesh()
    c = np.concatenate([v[tris].mean(axis=1), np.zeros((len(tris), 1))], axis=1)
    t = np.array([0.0, 2.0])
    q = np.zeros((2, len(tris), 4))
    q[..., 0] = 1.0
    q[1, :, 0], q[1, :, 3] = np.cos(0.05), np.sin(0.05)  # a small turn about z
    with h5py.File(os.path.join(out, "particles.h5"), "w") as f:
        f["time"] = t
        f["position"] = np.stack([c, c + [0.05, 0.0, 0.0]])
        f["orientation"] = q
        for n in ("velocity", "omega", "hydro_force"):
            f[n] = np.zeros((2, len(tris), 3))


class PlotHydrofracTest(unittest.TestCase):
    keep = os.environ.get("PF_KEEP_PLOTS")  # a folder: the synthetic run is copied there

    def run_plot(self, *args):
        """Runs plot_hydrofrac's main in this process (one matplotlib import for all tests)."""
        import plot_hydrofrac
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = plot_hydrofrac.main(list(args))
        return subprocess.CompletedProcess(args, rc, out.getvalue(), err.getvalue())

    def test_writes_all_figures(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, other = os.path.join(tmp, "with_frac"), os.path.join(tmp, "without_frac")
            os.makedirs(out)
            os.makedirs(other)
            r = Run(out, precracked=[0])
            r.failures([(1.0, r.path[1], 0), (2.0, r.other, 1), (3.0, r.path[2], 1)])
            write_fluid(out, [0.0, 1.0, 2.0, 3.0])
            write_probes(out)
            write_probes(other, scale=0.5)
            write_particles(out)
            p = self.run_plot(out, "--compare", other)
            self.assertEqual(p.returncode, 0, p.stderr)
            names = sorted(os.listdir(os.path.join(out, "plots")))
            expected = sorted(["failures_vs_time.png", "fracture_1.png",
                               "fracture_1.66667.png", "fracture_2.33333.png", "fracture_3.png",
                               "probe_pressure.png", "thresholds.png"])
            self.assertEqual(names, expected)
            for n in names:
                self.assertIn(os.path.join(out, "plots", n), p.stdout)
                self.assertGreater(os.path.getsize(os.path.join(out, "plots", n)), 1000)
            if self.keep:
                import shutil
                shutil.copytree(out, self.keep, dirs_exist_ok=True)

    def test_missing_inputs_are_skipped(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = Run(tmp)
            os.remove(os.path.join(tmp, "sample.h5"))
            r.failures([(1.0, r.path[0], 0), (2.0, r.path[1], 1)])
            p = self.run_plot(tmp, "--times", "1.5")
            self.assertEqual(p.returncode, 0, p.stderr)
            names = sorted(os.listdir(os.path.join(tmp, "plots")))
            self.assertEqual(names, ["failures_vs_time.png", "fracture_1.5.png"])
            self.assertIn("probes.h5", p.stderr)
            self.assertIn("sample.h5", p.stderr)

    def test_weibull_moment_fit_inverts_h_s(self):
        import plot_hydrofrac as ph
        for m in (1.0, 2.0, 5.0, 10.0, 30.0):
            self.assertAlmostEqual(ph.weibull_m_from_cv(ph.hs_of_m(m)), m, places=6)
        self.assertAlmostEqual(ph.hs_of_m(1.0), 1.0)
        self.assertAlmostEqual(ph.hs_of_m(5.0), 0.229, places=3)


if __name__ == "__main__":
    unittest.main()
