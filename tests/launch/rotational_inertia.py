#!/usr/bin/python3
"""The rotational inertia of the fluid inside a particle, against the unsteady Stokes solution.

usage: /usr/bin/python3 tests/launch/rotational_inertia.py OUT_DIR

Runs tests/scenes/rotating_sphere.toml (a sphere turning back and forth about z) with
fluid.lattice.interior_fluid_correction on (as shipped) and off, and fits the torque over the
last two periods as T = -C I_f alpha - D Omega (the two-step mean of the raw loads), with
I_f = 2/5 rho V R^2 the moment of inertia of the fluid a sphere's volume holds. The unsteady
Stokes equations give, for a sphere of radius R turning as Omega e^(-i w t) in unbounded fluid,
T = -8 pi mu R^3 Omega (1 + q R + q^2 R^2 / 3) / (1 + q R), q = (1 - i) / delta,
delta = sqrt(2 nu / w) (the rotary analogue of Stokes' oscillating sphere; Landau & Lifshitz,
Fluid Mechanics, sect. 24, problem 5). Its part in phase with Omega is D, its part in phase with
alpha is the outside fluid's added inertia C I_f. With the correction C must be within 5 % of
that; without it the sphere turns its interior fluid as well (C about one higher), which the
test requires to show (C above 1.5 x the solution). D must be within 5 % (measured: +2.4 %).
"""
import math
import os
import sys

from added_mass import check_fits, fit_oscillation, run_both

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "tests", "scenes", "rotating_sphere.toml")
RHO, NU, R, THETA, W = 1000.0, 1.0e-4, 8.0e-3, 0.1, 12.5
I_F = 0.4 * RHO * 4.0 / 3.0 * math.pi * R**3 * R**2  # the fluid of the sphere's volume, about z


def reference():
    """(C, D) of the unsteady Stokes solution for the scene's sphere."""
    delta = math.sqrt(2 * NU / W)
    qr = (1 - 1j) / delta * R
    g = (1 + qr + qr * qr / 3) / (1 + qr)
    mu = RHO * NU
    return -8 * math.pi * mu * R**3 * g.imag / W / I_F, 8 * math.pi * mu * R**3 * g.real


def fit(out):
    return fit_oscillation(out, "hydro_torque", 2, W, I_F, THETA * W)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    run_both(out, SCENE)
    c_ref, d_ref = reference()
    ok = check_fits("rotational_inertia", out, fit, c_ref, d_ref, "N m s", 1.5, d_tolerance=0.05)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
