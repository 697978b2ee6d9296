#!/usr/bin/python3
"""The inertia of the fluid inside a particle, against Stokes' oscillating sphere.

usage: /usr/bin/python3 tests/launch/added_mass.py OUT_DIR

Runs tests/scenes/oscillating_sphere.toml with fluid.lattice.interior_fluid_correction on (as
shipped) and off, and fits the force over the last two periods as F = -C rho V a - D v (the
two-step mean of the raw loads). Stokes (1851; Landau & Lifshitz, Fluid Mechanics, sect. 24)
gives, for an unbounded incompressible fluid, C = 1/2 + 9 delta / (4 R) and
D = 6 pi mu R (1 + R / delta), delta = sqrt(2 nu / w). With the correction C must be within 5 %
of that; without it the sphere carries its interior fluid as well (C about one higher), which the
test requires to show (C above 1.3 x Stokes). D is printed, not checked: the box walls and the
resolution of the 4-cell Stokes layer put it about 10 % above the unbounded value.
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "tests", "scenes", "oscillating_sphere.toml")
RHO, NU, R, A, W = 1000.0, 1.0e-4, 8.0e-3, 8.0e-4, 12.5


def run(out, scene):
    r = subprocess.run([os.path.join(ROOT, "launch", "run.sh"), scene, "--out", out, "--no-build",
                        "--force"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"added_mass: {scene} failed: {r.stderr.strip()[-400:]}")


def run_both(out, scene):
    """Runs the scene as shipped (correction on) into OUT/corrected and with it off into
    OUT/uncorrected."""
    os.makedirs(out, exist_ok=True)
    off = os.path.join(out, "uncorrected.toml")
    with open(scene) as f:
        text = f.read()
    assert "interior_fluid_correction = true" in text
    with open(off, "w") as f:
        f.write(text.replace("interior_fluid_correction = true", "interior_fluid_correction = false"))
    run(os.path.join(out, "corrected"), scene)
    run(os.path.join(out, "uncorrected"), off)


def fit_oscillation(out, dataset, component, w, inertia, rate):
    """Least-squares (C, D, relative residual) of the load over the last two periods as
    -C inertia rate'(t) - D rate(t), rate(t) = rate cos(w t)."""
    with h5py.File(os.path.join(out, "particles.h5"), "r") as f:
        t, load = f["time"][:], f[dataset][:, 0, component]
    dt = t[1] - t[0]
    # Row k holds the load of the step that ended at t_k; the mean of two rows removes the
    # period-two oscillation of covered cells and belongs to t_k - 1.5 dt.
    mean, tm = 0.5 * (load[2:] + load[1:-1]), t[2:] - 1.5 * dt
    sel = tm > tm[-1] - 2 * 2 * math.pi / w
    v, a = rate * np.cos(w * tm[sel]), -rate * w * np.sin(w * tm[sel])
    m = np.column_stack([-inertia * a, -v])
    (c, d), *_ = np.linalg.lstsq(m, mean[sel], rcond=None)
    residual = np.sqrt(np.mean((mean[sel] - m @ [c, d]) ** 2) / np.mean(mean[sel] ** 2))
    return c, d, residual


def check_fits(tag, out, fit, c_ref, d_ref, unit, uncorrected_above, d_tolerance=None):
    """Prints both runs' fits and returns whether they pass: the fitted form (residual <= 3 %),
    C within 5 % of c_ref with the correction, above uncorrected_above x c_ref without it, and D
    within d_tolerance of d_ref where one is given."""
    ok = True
    for name in ("corrected", "uncorrected"):
        c, d, res = fit(os.path.join(out, name))
        print(f"{tag}: {name}: C = {c:.4f} ({100 * (c / c_ref - 1):+.1f} % against "
              f"{c_ref:.4f}), D = {d:.4g} {unit} ({100 * (d / d_ref - 1):+.1f} % against "
              f"{d_ref:.4g}), fit residual {100 * res:.1f} %")
        failures = []
        if res > 0.03:
            failures.append(f"{name}: the load is not of the fitted form")
        if d_tolerance is not None and abs(d / d_ref - 1) > d_tolerance:
            failures.append(f"{name}: D is not within {100 * d_tolerance:g} % of the reference")
        if name == "corrected" and abs(c / c_ref - 1) > 0.05:
            failures.append("with the correction C is not within 5 % of the reference")
        if name == "uncorrected" and c < uncorrected_above * c_ref:
            failures.append("without the correction the interior fluid's inertia is gone")
        for f in failures:
            print(f"{tag}: FAIL: {f}")
        ok = ok and not failures
    return ok


def fit(out):
    return fit_oscillation(out, "hydro_force", 0, W, RHO * 4.0 / 3.0 * math.pi * R**3, A * W)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    run_both(out, SCENE)
    delta = math.sqrt(2 * NU / W)
    c_ref, d_ref = 0.5 + 9 * delta / (4 * R), 6 * math.pi * RHO * NU * R * (1 + R / delta)
    ok = check_fits("added_mass", out, fit, c_ref, d_ref, "N s/m", 1.3)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
