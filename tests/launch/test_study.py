#!/usr/bin/python3
"""Tests of the parameter study: launch/study_scenes.py (TOML emitter, overrides, grid),
launch/study_report.py on a synthetic study folder, and launch/study.sh's dry run and
argument errors. No simulation runs here."""
import contextlib
import csv
import glob
import io
import json
import math
import os
import subprocess
import sys
import tempfile
import tomllib
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAUNCH = os.path.join(ROOT, "launch")
sys.path.insert(0, LAUNCH)
import study_report as sr  # noqa: E402
import study_scenes as ss  # noqa: E402

SCENES = sorted(glob.glob(os.path.join(ROOT, "launch", "scenes", "*.toml")) +
                glob.glob(os.path.join(ROOT, "tests", "scenes", "*.toml")))
SMALL = os.path.join(ROOT, "tests", "scenes", "hydrofrac_small.toml")
FULL = os.path.join(ROOT, "launch", "scenes", "hydrofrac.toml")
COARSE = os.path.join(ROOT, "launch", "scenes", "hydrofrac_coarse.toml")
BUILD = os.environ.get("PF_BUILD", os.path.join(ROOT, "build"))


def load(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def flatten(d, prefix=""):
    """{dotted key: leaf value}; arrays of tables by index."""
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            for i, x in enumerate(v):
                out.update(flatten(x, f"{key}[{i}]."))
        else:
            out[key] = v
    return out


class Emitter(unittest.TestCase):
    def test_every_scene_round_trips(self):
        self.assertGreater(len(SCENES), 10)
        for path in SCENES:
            with self.subTest(scene=os.path.basename(path)):
                doc = load(path)
                self.assertEqual(tomllib.loads(ss.dumps(doc)), doc)

    def test_subset(self):
        doc = {"top": 1, "a": {"f": 0.1 + 0.2, "tiny": 5e-324, "big": 1.7976931348623157e308,
                               "neg": -0.0, "i": -2**63, "b": False, "s": 'q"\\\n\t\x7f\x01é',
                               "arr": [[1, 2], ["x"], []],
                               "sample": {"inl": {"from": [0.5, 1e-7], "k y": {"z": True}},
                                          "outline": [{"x": 0.0, "y": 1.0}, {"x": 2.5}]}},
               "t": [{"n": 1, "sub": {"m": 2}}, {"n": 2}], "e": {}}
        text = ss.dumps(doc, "a header\nover two lines")
        self.assertEqual(tomllib.loads(text), doc)
        self.assertIn("[[t]]", text)
        self.assertIn("[a.sample]", text)  # deeper tables are written inline
        self.assertIn('inl = { from = [0.5, 1e-07], "k y" = { z = true } }', text)
        self.assertIn("outline = [{ x = 0.0, y = 1.0 }, { x = 2.5 }]", text)
        self.assertTrue(text.startswith("# a header\n# over two lines\n"))
        inf = tomllib.loads(ss.dumps({"x": math.inf, "y": -math.inf, "z": math.nan}))
        self.assertEqual((inf["x"], inf["y"]), (math.inf, -math.inf))
        self.assertTrue(math.isnan(inf["z"]))
        with self.assertRaises(ValueError):
            ss.dumps({"x": 2**63})


class Overrides(unittest.TestCase):
    def check(self, base_path, **kw):
        base = load(base_path)
        doc = ss.apply_overrides(base, **kw)
        self.assertEqual(base, load(base_path), "the base dict must not change")
        a, b = flatten(base), flatten(doc)
        changed = {k for k in a.keys() | b.keys() if a.get(k, None) != b.get(k, None)}
        return doc, changed

    def test_only_the_study_keys_change(self):
        doc, changed = self.check(FULL, h_s=0.04, pressure_pa=120e3, seed=3)
        self.assertEqual(changed, {"solid.bonds.heterogeneity", "fluid.inlets[0].pressure",
                                   "run.seed"})
        self.assertEqual(doc["solid"]["bonds"]["heterogeneity"], 0.04)
        self.assertEqual(doc["fluid"]["inlets"][0]["pressure"], 120e3)
        self.assertEqual(doc["run"]["seed"], 3)
        doc, changed = self.check(SMALL, h_s=0.23, pressure_pa=300e3, seed=1, elements=120,
                                  boundary_spacing=0.003)
        self.assertEqual(changed, {"fluid.inlets[0].pressure", "run.seed",
                                   "solid.sample.elements", "solid.sample.boundary_spacing"})

    def test_mesh_seed_follows_the_seed_only_where_present(self):
        base = load(SMALL)
        self.assertNotIn("mesh_seed", ss.apply_overrides(base, 0.04, 1e5, 2)["solid"]["sample"])
        base["solid"]["sample"]["mesh_seed"] = 7
        self.assertEqual(ss.apply_overrides(base, 0.04, 1e5, 2)["solid"]["sample"]["mesh_seed"], 2)

    def test_missing_keys_are_refused(self):
        base = load(SMALL)
        del base["fluid"]["inlets"]
        with self.assertRaisesRegex(ss.StudyError, "fluid.inlets"):
            ss.apply_overrides(base, 0.04, 1e5, 2)
        base = load(SMALL)
        base["solid"]["bonds"]["weibull_shape"] = 5.0
        with self.assertRaisesRegex(ss.StudyError, "weibull_shape"):
            ss.apply_overrides(base, 0.04, 1e5, 2)

    def test_coarser_lattice_keeps_tau_and_channel_permeability(self):
        base = load(FULL)
        doc = ss.apply_overrides(base, 0.23, 240e3, 1, lattice_factor=2)
        lat, run = doc["fluid"]["lattice"], doc["run"]
        self.assertAlmostEqual(lat["dx"], 2 * base["fluid"]["lattice"]["dx"])
        self.assertAlmostEqual(run["dt"], 4 * base["run"]["dt"])
        self.assertEqual(doc["solid"]["substeps"], 4 * base["solid"]["substeps"])
        self.assertNotIn("channel_gamma", lat)
        # gamma 0.8 at tau = 0.5499: B = 0.8 s / (0.2 + s), k = (s / 3) dx^2 / (2 B) (eq. 14)
        nu, dt, dx = base["fluid"]["viscosity"], base["run"]["dt"], base["fluid"]["lattice"]["dx"]
        s_ = 3 * nu * dt / dx**2
        b = 0.8 * s_ / (0.2 + s_)
        self.assertAlmostEqual(lat["channel_permeability"] / (s_ / 3 * dx**2 / (2 * b)), 1.0)
        self.assertAlmostEqual(lat["channel_permeability"] / 8.3e-9, 1.0, delta=0.01)

    def test_coarser_lattice_keeps_the_permeability_of_porous_regions(self):
        base = load(FULL)
        base["fluid"]["solids"] = [{"shape": "box", "min": [0, 0, 0], "max": [1, 1, 1],
                                    "gamma": 0.8}, {"shape": "box", "min": [0, 0, 0],
                                                    "max": [1, 1, 1]}]
        doc = ss.apply_overrides(base, 0.23, 240e3, 1, lattice_factor=2)
        porous, solid = doc["fluid"]["solids"]
        self.assertNotIn("gamma", porous)
        self.assertAlmostEqual(porous["permeability"] / 8.3e-9, 1.0, delta=0.01)
        self.assertEqual(solid, {"shape": "box", "min": [0, 0, 0], "max": [1, 1, 1]})

    def test_grid(self):
        full = ss.plan(load(FULL), quick=False)
        self.assertEqual(len(full), 44)
        self.assertEqual(len({r["name"] for r in full}), 44)
        self.assertEqual(sum(r["group"] == "appendix_b" for r in full), 2)
        self.assertEqual(sum(r["group"] == "resolution" for r in full), 2)
        self.assertIn("hs0.23_p240k_s1", {r["name"] for r in full})
        quick = ss.plan(load(SMALL), quick=True)
        self.assertEqual(len(quick), 10)

    def test_a_base_too_coarse_for_the_resolution_pair_gets_a_finer_one(self):
        with contextlib.redirect_stderr(io.StringIO()) as err:
            full = ss.plan(load(COARSE), quick=False)
        self.assertEqual(len(full), 44)
        pair = [r for r in full if r["group"] == "resolution"]
        self.assertEqual([r["name"] for r in pair], ["hs0.23_p240k_s1_dx0.5",
                                                     "hs0.04_p240k_s1_dx0.5"])
        self.assertIn("no resolution pair at 2 dx", err.getvalue())
        # 8.33e-9 m^2 against the least of dx 1.6 mm at tau 0.55: (0.05 / 6) (1.6 mm)^2
        with self.assertRaisesRegex(ss.StudyError, "least is 2.13e-08"):
            ss.scaled_lattice(load(COARSE), 2)
        # twice as fine: the seed's own lattice, where the permeability is gamma 0.8's again
        fine, seed = load(COARSE), load(FULL)
        ss.scaled_lattice(fine, 0.5)
        for key in ("dx",):
            self.assertAlmostEqual(fine["fluid"]["lattice"][key], seed["fluid"]["lattice"][key])
        self.assertAlmostEqual(fine["run"]["dt"], seed["run"]["dt"])
        self.assertEqual(fine["solid"]["substeps"] * 4, load(COARSE)["solid"]["substeps"])
        back = load(FULL)
        ss.scaled_lattice(back, 1)
        self.assertAlmostEqual(fine["fluid"]["lattice"]["channel_permeability"] /
                               back["fluid"]["lattice"]["channel_permeability"], 1.0)
        bad = load(COARSE)
        bad["solid"]["substeps"] = 6
        with self.assertRaisesRegex(ss.StudyError, "solid.substeps"):
            ss.scaled_lattice(bad, 0.5)

    def test_written_scenes_read_back_and_pass_the_solvers_checks(self):
        with tempfile.TemporaryDirectory() as d:
            with contextlib.redirect_stdout(io.StringIO()):
                runs = ss.write_study(SMALL, d, quick=True)
            with open(os.path.join(d, "plan.txt")) as f:
                self.assertEqual(f.read().split(), [r["name"] for r in runs])
            for r in runs:
                scene = os.path.join(d, "scenes", r["name"] + ".toml")
                self.assertEqual(load(scene), ss.apply_overrides(
                    load(SMALL), r["h_s"], r["pressure_pa"], r["seed"], **r["extra"]))
                with open(os.path.join(d, "scenes", r["name"] + ".json")) as f:
                    p = json.load(f)
                self.assertEqual((p["h_s"], p["group"], p["scene"]),
                                 (r["h_s"], r["group"], scene))
            exes = [os.path.join(BUILD, e) for e in ("dem_solver/porefrac_dem",
                                                     "lbm_solver/porefrac_lbm")]
            if not all(os.access(e, os.X_OK) for e in exes):
                self.skipTest("solvers not built")
            for r in runs:
                for e in exes:
                    scene = os.path.join(d, "scenes", r["name"] + ".toml")
                    p = subprocess.run([e, "--scene", scene, "--check"], capture_output=True,
                                       text=True)
                    self.assertEqual(p.returncode, 0, p.stderr)
            with open(os.path.join(d, "plan.txt"), "a") as f:
                f.write("other\n")
            with self.assertRaisesRegex(ss.StudyError, "other runs"):
                ss.write_study(SMALL, d, quick=True)


def write_run(study, name, params, analysis=None, status="ok"):
    d = os.path.join(study, "runs", name)
    os.makedirs(d)
    with open(os.path.join(d, "study_params.json"), "w") as f:
        json.dump(dict(params, scene=f"/x/{name}.toml"), f)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"status": status, "fracture": {"sample": {"elements": 81}}}, f)
    if analysis is not None:
        with open(os.path.join(d, "fracture_analysis.json"), "w") as f:
            json.dump(analysis, f)


def analysis(q_m, shear, total):
    return {"q_m": q_m, "q": q_m, "v0": 3, "v1": 2,
            "failures": {"total": total, "tensile": total - shear, "shear": shear,
                         "shear_fraction": shear / total if total else None},
            "first_break_time": 1e-4, "breakthrough_time": None, "isolated_cracks": 1,
            "branches": 2, "fracture_length": {"total": 0.1, "main": 0.08}}


def welch_reference(m1, v1, n1, m2, v2, n2):
    """Welch's two-sided p-value from the t density integrated numerically (Simpson, in u = 1/t
    over the tail), independent of the library the report uses."""
    a, b = v1 / n1, v2 / n2
    t = abs(m1 - m2) / math.sqrt(a + b)
    nu = (a + b) ** 2 / (a * a / (n1 - 1) + b * b / (n2 - 1))
    c = math.gamma((nu + 1) / 2) / (math.sqrt(nu * math.pi) * math.gamma(nu / 2))

    def g(u):  # density at 1 / u, times 1 / u^2
        return 0.0 if u == 0 else c * (1 + 1 / (u * u * nu)) ** (-(nu + 1) / 2) / (u * u)

    n, h = 20000, 1 / t / 20000
    tail = h / 3 * sum((1 if k in (0, n) else 4 if k % 2 else 2) * g(k * h) for k in range(n + 1))
    return 2 * tail


class Report(unittest.TestCase):
    def make_study(self, d):
        m = {"group": "main", "elements": 80}
        p1, p2 = 180e3, 300e3
        # h_s 0.23: q_m 1.2, 1.6 and a null at 180 kPa; shear 1/4, 2/4, 3/4; a failed run
        write_run(d, "hs0.23_p180k_s1", dict(m, h_s=0.23, pressure_pa=p1, seed=1),
                  analysis(1.2, 1, 4))
        write_run(d, "hs0.23_p180k_s2", dict(m, h_s=0.23, pressure_pa=p1, seed=2),
                  analysis(1.6, 2, 4))
        write_run(d, "hs0.23_p180k_s3", dict(m, h_s=0.23, pressure_pa=p1, seed=3),
                  analysis(None, 3, 4))
        write_run(d, "hs0.23_p180k_s4", dict(m, h_s=0.23, pressure_pa=p1, seed=4), None,
                  status="error")
        write_run(d, "hs0.23_p300k_s1", dict(m, h_s=0.23, pressure_pa=p2, seed=1),
                  analysis(1.5, 4, 4))
        write_run(d, "hs0.04_p180k_s1", dict(m, h_s=0.04, pressure_pa=p1, seed=1),
                  analysis(2.0, 0, 5))
        write_run(d, "hs0.04_p180k_s2", dict(m, h_s=0.04, pressure_pa=p1, seed=2),
                  analysis(3.0, 1, 5))
        write_run(d, "hs0.04_p300k_s1", dict(m, h_s=0.04, pressure_pa=p2, seed=1),
                  analysis(None, 0, 0))
        f = {"group": "appendix_b", "elements": 120, "pressure_pa": p2, "seed": 1}
        write_run(d, "hs0.23_p300k_s1_e120", dict(f, h_s=0.23), analysis(1.1, 3, 6))
        write_run(d, "hs0.04_p300k_s1_e120", dict(f, h_s=0.04), analysis(1.3, 1, 4))
        with open(os.path.join(d, "joblog.tsv"), "w") as f:
            f.write("Seq\tHost\tStarttime\tJobRuntime\tSend\tReceive\tExitval\tSignal\tCommand\n"
                    "1\t:\t1000.0\t10.5\t0\t0\t0\t0\tx\n2\t:\t1001.0\t20.0\t0\t0\t1\t0\tx\n"
                    "2\t:\t2000.0\t5.0\t0\t0\t0\t0\tx\n")  # resumed later: the gap is no run time

    def test_statistics_files_and_verdict(self):
        with tempfile.TemporaryDirectory() as d:
            self.make_study(d)
            p = subprocess.run([sys.executable, os.path.join(LAUNCH, "study_report.py"), d],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(os.path.join(d, "study.json")) as f:
                doc = json.load(f)
            cell = {(c["h_s"], c["pressure_pa"]): c for c in doc["cells"]}
            c = cell[(0.23, 180e3)]
            self.assertEqual(c["runs"], 4)
            self.assertAlmostEqual(c["q_m"]["mean"], 1.4)
            self.assertAlmostEqual(c["q_m"]["std"], math.sqrt(0.08))  # (0.2² + 0.2²) / 1
            self.assertEqual((c["q_m"]["n"], c["q_m"]["missing"], c["q_m"]["failed"]), (2, 1, 1))
            self.assertAlmostEqual(c["shear_fraction"]["mean"], 0.5)
            self.assertAlmostEqual(c["shear_fraction"]["std"], 0.25)
            self.assertEqual(c["shear_fraction"]["n"], 3)
            c = cell[(0.04, 180e3)]
            self.assertAlmostEqual(c["q_m"]["mean"], 2.5)
            self.assertAlmostEqual(c["q_m"]["std"], math.sqrt(0.5))
            self.assertAlmostEqual(c["shear_fraction"]["mean"], 0.1)
            c = cell[(0.04, 300e3)]
            self.assertEqual((c["q_m"]["mean"], c["q_m"]["n"], c["q_m"]["missing"]), (None, 0, 1))
            self.assertIsNone(c["shear_fraction"]["mean"])
            self.assertIsNone(cell[(0.23, 300e3)]["q_m"]["std"])  # one value
            t = doc["trends"]
            self.assertEqual([x["holds"] for x in t["qm_lower_for_higher_hs"]], [True, None])
            self.assertEqual([x["holds"] for x in t["shear_higher_for_higher_hs"]], [True, None])
            # h_s 0.23: points (1.8, 25), (1.8, 50), (1.8, 75), (3, 100) in (100 kPa, %):
            # slope = Sxy / Sxx = 45 / 1.08
            self.assertAlmostEqual(t["shear_slope_percent_per_100kpa"]["0.23"], 45 / 1.08)
            self.assertIsNone(t["shear_slope_percent_per_100kpa"]["0.04"])  # one dp
            # residuals -25, 0, 25, 0: t = slope / se = sqrt(3) on 2 degrees of freedom, whose
            # two-sided tail is 1 - t / sqrt(2 + t^2) = 1 - sqrt(3 / 5)
            self.assertAlmostEqual(t["shear_slope_p"]["0.23"], 1 - math.sqrt(3 / 5))
            # Welch at 180 kPa, q_m 1.4 +- sqrt(0.08) (n 2) against 2.5 +- sqrt(0.5) (n 2)
            self.assertAlmostEqual(t["qm_lower_for_higher_hs"][0]["welch_p"],
                                   welch_reference(1.4, 0.08, 2, 2.5, 0.5, 2), places=6)
            self.assertIsNone(t["qm_lower_for_higher_hs"][1]["welch_p"])  # no value at 300 kPa
            self.assertTrue(t["appendix_b_shear_higher_for_higher_hs"])
            ab = {a["h_s"]: a for a in doc["appendix_b"]}
            self.assertEqual(ab[0.23]["coarse"]["name"], "hs0.23_p300k_s1")
            self.assertAlmostEqual(ab[0.23]["fine"]["shear_fraction"], 0.5)
            self.assertEqual(doc["failed_runs"], ["hs0.23_p180k_s4"])
            self.assertEqual(doc["wall_time"], {"jobs": 3, "sum_s": 35.5, "wall_s": 26.0})
            with open(os.path.join(d, "study.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(rows), 10)
            self.assertEqual(list(rows[0])[:16], list(sr.COLUMNS[:16]))
            by = {r["name"]: r for r in rows}
            self.assertEqual(by["hs0.23_p180k_s4"]["status"], "failed")
            self.assertEqual(by["hs0.23_p180k_s3"]["q_m"], "")
            self.assertEqual(by["hs0.04_p180k_s2"]["shear"], "1")
            for fig in sr.FIGS:
                path = os.path.join(d, "plots", fig)
                self.assertGreater(os.path.getsize(path), 1000, fig)
            self.assertIn("(1) q_m(h_s 0.23) < q_m(h_s 0.04)", p.stdout)
            self.assertIn("wall time 26 s", p.stdout)

    def test_no_runs_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            p = subprocess.run([sys.executable, os.path.join(LAUNCH, "study_report.py"), d],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1)


class StudySh(unittest.TestCase):
    SH = os.path.join(LAUNCH, "study.sh")

    def run_sh(self, *args):
        return subprocess.run([self.SH, *args], capture_output=True, text=True, timeout=60)

    def test_dry_run_quick_lists_ten_runs_and_writes_nothing(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "study")
            p = self.run_sh("--dry-run", "--quick", "--out", out, "--cores", "2")
            self.assertEqual(p.returncode, 0, p.stderr)
            runs = [line.split()[0] for line in p.stdout.splitlines() if line.startswith("hs")]
            self.assertEqual(len(runs), 10)
            self.assertEqual(len(set(runs)), 10)
            self.assertEqual(sum(r.endswith("_e120") for r in runs), 2)
            self.assertFalse(os.path.exists(out))

    def test_dry_run_full_lists_44_runs(self):
        p = self.run_sh("--dry-run", "--out", "/nonexistent/study")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(sum(line.startswith("hs") for line in p.stdout.splitlines()), 44)

    def test_bad_arguments_exit_2_with_one_line(self):
        for args in (["--cores", "0"], ["--cores", "two"], ["--cores"], ["--bogus"],
                     ["--scene", "/nonexistent.toml"], ["--profile", "/nonexistent"],
                     ["stray"]):
            with self.subTest(args=args):
                p = self.run_sh("--dry-run", "--quick", *args)
                self.assertEqual(p.returncode, 2)
                self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
                self.assertIn("study.sh:", p.stderr)


if __name__ == "__main__":
    unittest.main()
