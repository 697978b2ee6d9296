#!/usr/bin/python3
"""Scenes of the parameter study (seed §3.2.3, figs. 14-15, App. B): the grid, the overrides
of a base scene, and a TOML emitter for the subset the scenes use.

usage: /usr/bin/python3 launch/study_scenes.py --base SCENE --out DIR [--quick] [--dry-run]

Writes DIR/scenes/NAME.toml and DIR/scenes/NAME.json (the run's study parameters) for every
run of the grid and DIR/plan.txt (the run names, one a line, in a fixed order), then prints
one line per run. --dry-run writes nothing. Exit status 2 with a one-line message when the
base scene lacks a key the study changes, or DIR holds a study with another plan.

Grid (full, on launch/scenes/hydrofrac.toml): h_s {0.23, 0.04} x dp {120, 180, 240, 300} kPa
x seed 1..5 ("main"), plus the App. B pair ("appendix_b"): dp 240 kPa, both h_s, seed 1, a
finer sample of 989 elements. The seed's boundary spacing for it (0.00215 m) leaves boundary
triangles too small for the 1.2 mm dilation radius, and spacings below 0.0053 m either do that
or need more DEM substeps than the scene's, so the study uses 0.0053 m (989 elements reached,
1412 interior edges; seed: 1309). --quick, on tests/scenes/hydrofrac_small.toml: h_s {0.23,
0.04} x dp {180, 300} kPa x seed 1..2, and the pair at 300 kPa with 120 elements (119 reached;
doubling needs more substeps from 134 on). The full grid adds the "resolution" pair: the main
run of seed 1 at 240 kPa, both h_s, on a lattice twice as coarse at the same tau and channel
permeability (dx 0.8 mm, dt x 4, DEM substeps x 4; name suffix _dx2). A base whose channels a
lattice twice as coarse cannot hold (even fully solid cells would conduct more: the fluid
refuses such a scene), launch/scenes/hydrofrac_coarse.toml (dx 0.8 mm), gets the pair on a
lattice twice as fine instead (_dx0.5: dx / 2, dt / 4, substeps / 4). The quick sample has no
pair: its dx 0.8 mm cannot be coarsened and a finer lattice would cost 32 times as much, so
the quick grid leaves it out.

Overrides, and nothing else: solid.bonds.heterogeneity, the pressure of every pressure entry
of [[fluid.inlets]], run.seed, solid.sample.mesh_seed (only where the base scene has it: a
re-drawn mesh per seed), and for App. B solid.sample.elements and boundary_spacing.
"""
import argparse
import copy
import json
import math
import os
import re
import sys
import tomllib

HS = (0.23, 0.04)
FULL = {"pressures": (120e3, 180e3, 240e3, 300e3), "seeds": (1, 2, 3, 4, 5),
        "fine": {"pressure": 240e3, "seed": 1, "elements": 989, "boundary_spacing": 0.0053},
        "lattice": {"pressure": 240e3, "seed": 1, "factors": (2, 0.5)}}
QUICK = {"pressures": (180e3, 300e3), "seeds": (1, 2),
         "fine": {"pressure": 300e3, "seed": 1, "elements": 120}}
MAX_SUBSTEPS = 100000  # the solid scene's bound


class StudyError(Exception):
    """A base scene or study folder the study cannot use; the message names the key or file."""


# --- TOML emitter -------------------------------------------------------------------------
# Tables up to this depth get [headers] (arrays of tables [[headers]]); deeper ones are
# written inline, as the scenes write boundary conditions, cracks and outlines.
HEADER_DEPTH = 2
BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f",
           "\r": "\\r"}


def _key(k):
    return k if BARE_KEY.match(k) else _string(k)


def _string(s):
    out = []
    for c in s:
        if c in ESCAPES:
            out.append(ESCAPES[c])
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append(f"\\u{ord(c):04X}")
        else:
            out.append(c)
    return '"' + "".join(out) + '"'


def _value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        if not -2**63 <= v < 2**63:
            raise ValueError(f"integer {v} does not fit TOML's 64 bits")
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)  # shortest string that reads back to the same double
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        if not v:
            return "{}"
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def _is_table_array(v):
    return isinstance(v, list) and v and all(isinstance(x, dict) for x in v)


def _emit_table(table, path, lines):
    depth = len(path) + 1
    nested = lambda v: depth <= HEADER_DEPTH and (isinstance(v, dict) or _is_table_array(v))
    for k, v in table.items():
        if not nested(v):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in table.items():
        if not nested(v):
            continue
        name = ".".join(_key(p) for p in path + [k])
        for item in ([v] if isinstance(v, dict) else v):
            lines.append("")
            lines.append(f"[{name}]" if isinstance(v, dict) else f"[[{name}]]")
            _emit_table(item, path + [k], lines)


def dumps(doc, header=""):
    """TOML text of a dict as tomllib returns it (no dates)."""
    lines = [f"# {h}" for h in header.splitlines()]
    _emit_table(doc, [], lines)
    return "\n".join(lines).lstrip("\n") + "\n"


# --- the study ----------------------------------------------------------------------------
def _table(doc, dotted):
    t = doc
    for part in dotted.split("."):
        t = t.get(part) if isinstance(t, dict) else None
        if not isinstance(t, dict):
            raise StudyError(f"base scene has no [{dotted}] table")
    return t


def scaled_lattice(doc, factor):
    """The same sample on a lattice `factor` times coarser (below 1: finer) at the same
    relaxation time: dx x f, dt x f^2, DEM substeps x f^2 (the same DEM substep), and the
    channels' permeability held (a channel_gamma, and the gamma of a porous [[fluid.solids]]
    region, is replaced by the permeability it gives at the base lattice)."""
    lattice = _table(doc, "fluid.lattice")
    run, fluid, solid = _table(doc, "run"), _table(doc, "fluid"), _table(doc, "solid")
    dx, dt, nu = lattice["dx"], run["dt"], fluid["viscosity"]
    s = 3 * nu * dt / dx**2  # tau - 1/2

    def permeability(g):
        b = g * s / ((1 - g) + s)  # seed eq. 14
        return s / 3 / (2 * b) * dx**2

    if "channel_gamma" in lattice:
        lattice["channel_permeability"] = permeability(lattice.pop("channel_gamma"))
    for region in fluid.get("solids", []):
        if 0 < region.get("gamma", 1.0) < 1:
            region["permeability"] = permeability(region.pop("gamma"))
    least = permeability(1.0) * factor**2  # a fully solid cell's on the new lattice
    held = [lattice.get("channel_permeability")]
    held += [r.get("permeability") for r in fluid.get("solids", [])]
    if any(k is not None and k < least for k in held):
        raise StudyError(f"fluid.lattice.dx: a lattice {factor:g} times as coarse cannot hold "
                         f"the channels' permeability (its least is {least:.3g} m^2)")
    substeps = solid.get("substeps", 1) * factor**2
    if substeps != round(substeps) or substeps < 1:
        raise StudyError(f"solid.substeps: {solid.get('substeps', 1)} x {factor:g}^2 is not a "
                         "whole number of substeps")
    if substeps > MAX_SUBSTEPS:
        raise StudyError(f"solid.substeps: the coarser lattice needs {substeps:g} substeps")
    lattice["dx"] = dx * factor
    run["dt"] = dt * factor**2
    solid["substeps"] = int(round(substeps))


def resolution_factor(base_doc, factors):
    """The first of `factors` whose lattice the base scene allows (None if none does), with a
    line on stderr for each refused."""
    for f in factors:
        try:
            scaled_lattice(copy.deepcopy(base_doc), f)
            return f
        except StudyError as e:
            print(f"study_scenes: no resolution pair at {f:g} dx: {e}", file=sys.stderr)
    return None


def apply_overrides(base, h_s, pressure_pa, seed, elements=None, boundary_spacing=None,
                    lattice_factor=None):
    """A copy of the base scene dict with the study's keys set."""
    doc = copy.deepcopy(base)
    if lattice_factor is not None:
        scaled_lattice(doc, lattice_factor)
    bonds = _table(doc, "solid.bonds")
    if "weibull_shape" in bonds:
        raise StudyError("base scene sets solid.bonds.weibull_shape; the study sets "
                         "solid.bonds.heterogeneity instead")
    bonds["heterogeneity"] = float(h_s)
    inlets = [i for i in doc.get("fluid", {}).get("inlets", []) if i.get("type") == "pressure"]
    if not inlets:
        raise StudyError("base scene has no [[fluid.inlets]] entry of type pressure")
    for inlet in inlets:
        inlet["pressure"] = float(pressure_pa)
    doc.setdefault("run", {})["seed"] = int(seed)
    sample = _table(doc, "solid.sample")
    if "mesh_seed" in sample:
        sample["mesh_seed"] = int(seed)
    if elements is not None:
        sample.pop("element_size", None)  # exactly one of the two may be given
        sample["elements"] = int(elements)
    if boundary_spacing is not None:
        sample["boundary_spacing"] = float(boundary_spacing)
    return doc


def run_name(h_s, pressure_pa, seed, elements=None, lattice_factor=None):
    name = f"hs{h_s:g}_p{pressure_pa / 1e3:g}k_s{seed}"
    name += f"_e{elements}" if elements is not None else ""
    return name + (f"_dx{lattice_factor}" if lattice_factor is not None else "")


def plan(base_doc, quick):
    """The study's runs, in a fixed order: dicts of name, group, h_s, pressure_pa, seed,
    elements (the requested count) and the override keywords."""
    grid = QUICK if quick else FULL
    sample = _table(base_doc, "solid.sample")
    coarse = sample.get("elements")
    runs = []
    for h_s in HS:
        for p in grid["pressures"]:
            for s in grid["seeds"]:
                runs.append({"name": run_name(h_s, p, s), "group": "main", "h_s": h_s,
                             "pressure_pa": p, "seed": s, "elements": coarse, "extra": {}})
    fine = grid["fine"]
    for h_s in HS:
        extra = {k: fine[k] for k in ("elements", "boundary_spacing") if k in fine}
        runs.append({"name": run_name(h_s, fine["pressure"], fine["seed"], fine["elements"]),
                     "group": "appendix_b", "h_s": h_s, "pressure_pa": fine["pressure"],
                     "seed": fine["seed"], "elements": fine["elements"], "extra": extra})
    lat = grid.get("lattice")
    if lat:  # twice as coarse, or twice as fine where the channels need the resistance
        lat = dict(lat, factor=resolution_factor(base_doc, lat["factors"]))
    for h_s in HS if lat and lat["factor"] else ():
        runs.append({"name": run_name(h_s, lat["pressure"], lat["seed"],
                                      lattice_factor=lat["factor"]),
                     "group": "resolution", "h_s": h_s, "pressure_pa": lat["pressure"],
                     "seed": lat["seed"], "elements": coarse, "lattice_factor": lat["factor"],
                     "extra": {"lattice_factor": lat["factor"]}})
    return runs


def load(path):
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise StudyError(f"{path}: cannot read ({e.strerror})")
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: not valid TOML ({e})")


def write_study(base_path, out_dir, quick, dry_run=False):
    base = load(base_path)
    runs = plan(base, quick)
    names = "".join(r["name"] + "\n" for r in runs)
    plan_path = os.path.join(out_dir, "plan.txt")
    if os.path.exists(plan_path):
        with open(plan_path) as f:
            if f.read() != names:
                raise StudyError(f"{plan_path}: --out holds a study with other runs; "
                                 "choose another --out")
    scenes = os.path.join(out_dir, "scenes")
    for r in runs:
        doc = apply_overrides(base, r["h_s"], r["pressure_pa"], r["seed"], **r["extra"])
        scene = os.path.join(scenes, r["name"] + ".toml")
        if not dry_run:
            text = dumps(doc, f"{r['name']}: generated by launch/study_scenes.py from "
                              f"{os.path.abspath(base_path)}")
            if tomllib.loads(text) != doc:  # the emitter must never change a value
                raise StudyError(f"{scene}: emitted TOML does not read back equal")
            os.makedirs(scenes, exist_ok=True)
            with open(scene, "w") as f:
                f.write(text)
            params = {k: r[k] for k in ("h_s", "pressure_pa", "seed", "elements", "group")}
            params["lattice_factor"] = r.get("lattice_factor", 1)
            params["scene"] = os.path.abspath(scene)
            with open(os.path.join(scenes, r["name"] + ".json"), "w") as f:
                json.dump(params, f, indent=2)
                f.write("\n")
        print(f"{r['name']:<24} group={r['group']:<10} h_s={r['h_s']:g} "
              f"pressure_pa={r['pressure_pa']:g} seed={r['seed']} elements={r['elements']}")
    if not dry_run:
        with open(plan_path, "w") as f:
            f.write(names)
    return runs


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--base", required=True, help="base scene")
    p.add_argument("--out", required=True, help="study folder")
    p.add_argument("--quick", action="store_true")
    p.add_argument("--dry-run", action="store_true")
    a = p.parse_args(argv)
    try:
        write_study(a.base, a.out, a.quick, a.dry_run)
    except StudyError as e:
        print(f"study_scenes: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
