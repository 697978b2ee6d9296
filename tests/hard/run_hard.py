#!/usr/bin/python3
"""The hard-case suite: every scene in tests/scenes/hard/ states what it expects in its header.

usage: /usr/bin/python3 tests/hard/run_hard.py OUT_DIR [SCENE ...]   (default: every scene)

  # expect: bounded            the run ends with status 0 and passes its checks
  # expect: refused KEY        exit status 2, a message naming 'KEY', nothing written
  # expect: stopped REGEX      exit status 1 (the run stopped itself) with REGEX in its output
  # says: REGEX               a bounded run prints REGEX (run.sh's output or a log in its folder)
  # check: NAME[=VALUE] ...    checks of a bounded run:
      finite                   every number in the run's HDF5 output is finite
      mass[=TOL]               the fluid's mass (sum of the pressure over the cells, a closed
                               box) stays within TOL (default 1e-10) of the first snapshot's,
                               relative
      speed_below=U            no fluid speed in any snapshot above U (m/s)
      particle_speed_below=U   no particle speed in particles.h5 above U (m/s)
      probe_max_below=R        no probe pressure above R times the largest inlet pressure
      all_bonds_break          one failure per bond that was not pre-cracked, and the fluid
                               opened exactly that many channels
Runs each scene with launch/run.sh --no-build into OUT_DIR/NAME; prints one line per case with
what it measured; exit status 1 if any case fails.
"""
import glob
import os
import re
import subprocess
import sys
import tomllib

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, "tests", "scenes", "hard")


def header(path):
    expect, checks = None, {}
    says = []
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = re.match(r"# expect: (bounded|refused (\S+)|stopped (.+?))\s*$", line)
            if m:
                expect = ("refused", m.group(2)) if m.group(2) else \
                    ("stopped", m.group(3)) if m.group(3) else ("bounded", None)
            if line.startswith("# says:"):
                says.append(line.split(":", 1)[1].strip())
            if line.startswith("# check:"):
                for tok in line.split(":", 1)[1].split():
                    k, _, v = tok.partition("=")
                    checks[k] = float(v) if v else None
    if expect is None:
        raise SystemExit(f"run_hard: {path}: no '# expect:' line")
    if says:
        checks["says"] = says
    return expect, checks


def h5_numbers(path):
    out = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda _, d: out.append(d[()]) if isinstance(d, h5py.Dataset) and
                     np.issubdtype(d.dtype, np.number) else None)
    return out


def fluid_snapshots(out):
    return sorted(glob.glob(os.path.join(out, "fluid_*.h5")))


def check_finite(out, scene, _):
    # sample.h5 describes the input and marks "no bond" with NaN thresholds.
    files = [p for p in glob.glob(os.path.join(out, "*.h5")) if not p.endswith("sample.h5")]
    bad = [os.path.basename(p) for p in files if not all(np.isfinite(a).all()
                                                          for a in h5_numbers(p))]
    return not bad, f"{len(files)} files" + (f", non-finite in {bad}" if bad else " finite")


def check_mass(out, scene, tol):
    tol = 1e-10 if tol is None else tol
    snaps = fluid_snapshots(out)
    rho, dx, dt = scene["fluid"]["density"], scene["fluid"]["lattice"]["dx"], scene["run"]["dt"]
    sums, n = [], 0
    for p in snaps:
        with h5py.File(p, "r") as f:
            pr = f["pressure"][()]
            sums.append(float(pr.sum()))
            n = pr.size
    scale = n * rho * (dx / dt) ** 2 / 3.0  # sum of rho_0 c_s^2 over the cells
    drift = max(abs(s - sums[0]) for s in sums) / scale
    return len(snaps) > 1 and drift <= tol, \
        f"mass drift {drift:.2e} over {len(snaps)} snapshots (bound {tol:g})"


def check_speed(out, scene, limit):
    top = 0.0
    for p in fluid_snapshots(out):
        with h5py.File(p, "r") as f:
            top = max(top, float(np.linalg.norm(f["velocity"][()], axis=-1).max()))
    return top <= limit, f"max speed {top:.4g} m/s (bound {limit:g})"


def check_particle_speed(out, scene, limit):
    with h5py.File(os.path.join(out, "particles.h5"), "r") as f:
        top = float(np.linalg.norm(f["velocity"][()], axis=-1).max())
    return top <= limit, f"max particle speed {top:.4g} m/s (bound {limit:g})"


def check_says(out, scene, patterns, printed=""):
    text = printed
    for log in glob.glob(os.path.join(out, "*.log")):
        with open(log) as f:
            text += f.read()
    missing = [p for p in patterns if re.search(p, text) is None]
    return not missing, "prints " + ", ".join(f"'{p}'" for p in patterns) + \
        (f"; missing {missing}" if missing else "")


def check_probe(out, scene, ratio):
    p_in = max(i["pressure"] for i in scene["fluid"]["inlets"] if i.get("type") == "pressure")
    with h5py.File(os.path.join(out, "probes.h5"), "r") as f:
        top = float(f["pressure"][()].max())
    return top <= ratio * p_in, f"probe max {top / p_in:.3f} x inlet (bound {ratio:g})"


def check_bonds(out, scene, _):
    with h5py.File(os.path.join(out, "sample.h5"), "r") as f:
        bonds = int(((f["bond"][()] >= 0) & (f["precracked"][()] == 0)).sum())
    with h5py.File(os.path.join(out, "failures.h5"), "r") as f:
        ids = f["bond"][()]
    with open(os.path.join(out, "fluid.log")) as f:
        m = re.search(r"(\d+) flow channels opened", f.read())
    opened = int(m.group(1)) if m else -1
    ok = len(ids) == bonds and len(set(ids.tolist())) == bonds and opened == bonds
    return ok, f"{len(ids)} failures ({len(set(ids.tolist()))} bonds) of {bonds}, " \
               f"{opened} channels opened"


CHECKS = {"finite": check_finite, "mass": check_mass, "speed_below": check_speed,
          "particle_speed_below": check_particle_speed,
          "probe_max_below": check_probe, "all_bonds_break": check_bonds}


def run_case(path, out_root):
    name = os.path.splitext(os.path.basename(path))[0]
    (kind, key), checks = header(path)
    out = os.path.join(out_root, name)
    subprocess.run(["rm", "-rf", out], check=True)
    p = subprocess.run([os.path.join(ROOT, "launch", "run.sh"), path, "--out", out,
                        "--no-build"], capture_output=True, text=True)
    if kind == "refused":
        named = f"key '{key}'" in p.stderr
        ok = p.returncode == 2 and named and not os.path.exists(out)
        return ok, [f"exit {p.returncode}, names {key}: {named}, output written: "
                    f"{os.path.exists(out)}"]
    if kind == "stopped":
        said = re.search(key, p.stdout + p.stderr) is not None
        return p.returncode == 1 and said, [f"exit {p.returncode}, says '{key}': {said}"]
    if p.returncode != 0:
        return False, [f"exit {p.returncode}: {p.stderr.strip().splitlines()[-1:]}"]
    with open(path, "rb") as f:
        scene = tomllib.load(f)
    results = [check_says(out, scene, v, p.stdout + p.stderr) if k == "says" else
               CHECKS[k](out, scene, v) for k, v in checks.items()]
    return all(ok for ok, _ in results), [msg for _, msg in results]


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    out_root, scenes = argv[0], argv[1:] or sorted(glob.glob(os.path.join(SCENES, "*.toml")))
    os.makedirs(out_root, exist_ok=True)
    failed = 0
    for path in scenes:
        ok, notes = run_case(path, out_root)
        failed += not ok
        print(f"{'PASS' if ok else 'FAIL'} {os.path.basename(path)}: {'; '.join(notes)}",
              flush=True)
    print(f"hard cases: {len(scenes) - failed} of {len(scenes)} passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
