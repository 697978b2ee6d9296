#!/usr/bin/python3
"""Hydrofracturing figures of a run directory (seed figs. 5b, 7, 8, 10-12), as PNGs in OUT/plots/.

usage: /usr/bin/python3 launch/plot_hydrofrac.py OUT [--times T ...] [--compare OTHER_OUT]
           [--weibull-m M] [--weibull-scale S] [--outlet SIDE]

  probe_pressure.png    normalised pressure increment (p - p(0)) / max(p - p(0)) at each probe
                        of OUT/probes.h5 against time (fig. 7); --compare OTHER_OUT overlays a
                        second run dashed (fig. 7a vs 7b), the legend names both run directories
  fracture_<t>.png      at each time T (default: 4 times evenly spaced from the first
                        to the last failure, or a quarter, half, three quarters
                        and all of the run when nothing broke): grain cores of
                        OUT/sample.h5 in light grey, broken bonds along their mesh edge (red
                        tensile, blue shear), pre-crack in black, hole outline (figs. 8a-d, 10);
                        if a fluid snapshot (fluid.xdmf + fluid_NNNNNN.h5) lies near T, a second
                        panel shows the in-plane speed |(u_x, u_y)| in the cell layer nearest the
                        slab's mid-plane z0 + thickness / 2 (figs. 8e-h). Grains and edges move
                        with the particles of OUT/particles.h5 (frame at or before T, relative to
                        the first frame) when every triangle's particle id is in that file;
                        otherwise they are drawn at their initial positions. Without sample.h5
                        the failures are drawn as dots at their logged positions (fig. 10j);
                        with neither, only the flow panel is drawn.
  failures_vs_time.png  cumulative tensile and shear failures against time (fig. 12)
  thresholds.png        density histogram of the bonded edges' thresholds against the Weibull
                        density of shape M and scale S (fig. 5b); without --weibull-m, m is fitted
                        by moments (CV = h_s(m) solved by bisection), and without --weibull-scale
                        the scale is mean / Gamma(1 + 1/m)

A vertical dotted line marks the breakthrough time (launch/fracture_summary.py) where known.
A missing input skips its figure with a one-line note; the files written are printed.
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fracture_summary as fs  # noqa: E402

DPI = 110


def note(msg):
    print(f"plot_hydrofrac: {msg}", file=sys.stderr)


def try_load(loader, path):
    try:
        return loader(path)
    except fs.InputError as e:
        note(f"{e}; skipped what needs it")
        return None


def load_probes(out_dir):
    path = os.path.join(out_dir, "probes.h5")
    if not os.path.isfile(path):
        raise fs.InputError(f"{path}: missing")
    try:
        with h5py.File(path, "r") as f:
            t, p = f["time"][()], f["pressure"][()]
            names = [n.decode() if isinstance(n, bytes) else str(n) for n in f["names"][()]] \
                if "names" in f else [f"probe {i}" for i in range(p.shape[1])]
    except (OSError, KeyError) as e:
        raise fs.InputError(f"{path}: cannot read ({e})")
    if p.ndim != 2 or p.shape[0] != t.shape[0]:
        raise fs.InputError(f"{path}: malformed: pressure is not time x probes")
    return t, p, names


def breakthrough_time(failures, sample, outlet):
    if failures is None or sample is None:
        return None
    return fs.breakthrough(sample, failures, outlet)[0]


def mark_breakthrough(ax, t_bt):
    if t_bt is not None:
        ax.axvline(t_bt, color="k", ls=":", lw=1, label=f"breakthrough t = {t_bt:.4g} s")


def plot_probe_pressure(out_dir, plots, compare, t_bt):
    runs = [out_dir] + ([compare] if compare else [])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = False
    for r, style in zip(runs, ("-", "--")):
        try:
            t, p, names = load_probes(r)
        except fs.InputError as e:
            note(f"{e}; {'probe_pressure.png skipped' if r == out_dir else 'no comparison'}")
            if r == out_dir:
                plt.close(fig)
                return []
            continue
        label = os.path.basename(os.path.normpath(r))
        for k, name in enumerate(names):
            dp = p[:, k] - p[0, k]
            peak = np.max(dp) if dp.size else 0.0
            if not peak > 0:
                peak = np.max(np.abs(dp)) if dp.size else 0.0
            ax.plot(t, dp / peak if peak > 0 else dp, style, color=f"C{k % 10}",
                    label=f"{label}: {name}")
            drawn = True
    if not drawn:
        plt.close(fig)
        note("probes.h5 holds no probe; probe_pressure.png skipped")
        return []
    mark_breakthrough(ax, t_bt)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("(p - p(0)) / max(p - p(0))")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return [save(fig, plots, "probe_pressure.png")]


def save(fig, plots, name):
    path = os.path.join(plots, name)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def plot_failures_vs_time(failures, plots, t_bt):
    if failures is None:
        return []
    t = failures["time"]
    if t.size == 0:
        note("failures.h5 holds no failure; failures_vs_time.png skipped")
        return []
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for mode, name, colour in ((fs.TENSILE, "tensile", "tab:red"), (fs.SHEAR, "shear",
                                                                     "tab:blue")):
        tm = t[failures["mode"] == mode]
        ax.step(np.concatenate(([0.0], tm)), np.arange(tm.size + 1), where="post",
                color=colour, label=f"{name} ({tm.size})")
    mark_breakthrough(ax, t_bt)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("cumulative failures")
    ax.set_xlim(left=0.0)
    ax.grid(alpha=0.3)
    ax.legend()
    return [save(fig, plots, "failures_vs_time.png")]


def hs_of_m(m):
    g1 = math.gamma(1 + 1 / m)
    return math.sqrt(max(math.gamma(1 + 2 / m) - g1 * g1, 0.0)) / g1


def weibull_m_from_cv(cv):
    """m with h_s(m) = cv, by bisection in log m over [0.1, 500] (h_s decreases with m)."""
    lo, hi = math.log(0.1), math.log(500.0)
    if cv >= hs_of_m(0.1):
        return 0.1
    if cv <= hs_of_m(500.0):
        return 500.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if hs_of_m(math.exp(mid)) > cv:
            lo = mid
        else:
            hi = mid
    return math.exp(0.5 * (lo + hi))


def weibull_pdf(x, m, scale):
    z = np.clip(x, 0, None) / scale
    return m / scale * z ** (m - 1) * np.exp(-z ** m)


def plot_thresholds(sample, plots, m, scale):
    if sample is None:
        return []
    th = sample["threshold"]
    th = th[(sample["bond"] >= 0) & np.isfinite(th)]
    if th.size == 0:
        note("sample.h5 has no bonded edge with a threshold; thresholds.png skipped")
        return []
    mean, cv = float(th.mean()), float(th.std() / th.mean()) if th.mean() else 0.0
    fitted = m is None
    if fitted:
        m = weibull_m_from_cv(cv) if cv > 0 else 500.0
    if scale is None:
        scale = mean / math.gamma(1 + 1 / m)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.hist(th, bins=max(10, min(60, int(np.sqrt(th.size)) * 2)), density=True,
            color="0.7", edgecolor="0.4", label=f"{th.size} bonds, h_s = {cv:.3g}")
    hi = max(th.max(), scale * 2) * 1.05
    x = np.linspace(0, hi, 400)
    ax.plot(x, weibull_pdf(x, m, scale), "k-",
            label=f"Weibull m = {m:.3g}, scale = {scale:.3g}" + (" (moment fit)" if fitted
                                                                  else ""))
    ax.set_xlim(0, hi)
    ax.set_xlabel("bond strength threshold")
    ax.set_ylabel("density")
    ax.legend()
    ax.grid(alpha=0.3)
    return [save(fig, plots, "thresholds.png")]


def quat_matrix(q):
    """Rotation matrices of quaternions (..., 4) as (w, x, y, z)."""
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


class Motion:
    """Rigid motion of each DEM particle from the first frame of particles.h5 to a time."""

    def __init__(self, out_dir, sample):
        self.ok = False
        path = os.path.join(out_dir, "particles.h5")
        if sample is None or not os.path.isfile(path):
            return
        try:
            with h5py.File(path, "r") as f:
                self.t = f["time"][()]
                self.x = f["position"][()]
                self.q = f["orientation"][()]
        except (OSError, KeyError) as e:
            note(f"{path}: cannot read ({e}); grains drawn at initial positions")
            return
        pid = sample["particle"]
        if self.t.size == 0 or pid.size == 0 or pid.min() < 0 or pid.max() >= self.x.shape[1]:
            note(f"{path}: particle ids of sample.h5 not all in it; grains at initial positions")
            return
        self.ok = True

    def apply(self, points, pid, t):
        """points (..., 2) belonging to particles pid (...) moved to time t."""
        if not self.ok:
            return points
        k = max(0, int(np.searchsorted(self.t, t, side="right")) - 1)
        r = quat_matrix(self.q[k, pid]) @ np.swapaxes(quat_matrix(self.q[0, pid]), -1, -2)
        d = np.zeros(points.shape[:-1] + (3,))
        d[..., :2] = points - self.x[0, pid, :2]
        moved = np.einsum("...ij,...j->...i", r, d)[..., :2] + self.x[k, pid, :2]
        return moved


def fluid_snapshots(out_dir):
    """[(time, path)] of the fluid snapshots, with (origin zyx, spacing), from fluid.xdmf."""
    path = os.path.join(out_dir, "fluid.xdmf")
    if not os.path.isfile(path):
        return [], None
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        note(f"{path}: malformed ({e}); no flow panels")
        return [], None
    snaps, geom = [], None
    for grid in root.iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        time = grid.find("Time")
        items = grid.findall("Geometry/DataItem")
        files = [d.text for d in grid.iter("DataItem") if d.text and ".h5:" in d.text]
        if time is None or len(items) != 2 or not files:
            continue
        geom = (np.array(items[0].text.split(), float), float(items[1].text.split()[0]))
        snaps.append((float(time.get("Value")), os.path.join(out_dir, files[0].split(":")[0])))
    return snaps, geom


def nearest_snapshot(snaps, t):
    if not snaps:
        return None
    times = np.array([s[0] for s in snaps])
    i = int(np.argmin(np.abs(times - t)))
    tol = 0.5 * np.median(np.diff(times)) if times.size > 1 else 0.05 * max(abs(t), 1e-300)
    return snaps[i] if abs(times[i] - t) <= tol * (1 + 1e-9) else None


def draw_outline(ax, sample):
    a = sample["attrs"]
    hole = fs.hole_of(sample)
    if hole is not None:
        ax.add_patch(plt.Circle(hole[0], hole[1], fill=False, color="k", lw=1.2))
    if "crack" in a:
        cr = np.asarray(a["crack"], float).reshape(2, 2)
        ax.plot(cr[:, 0], cr[:, 1], "k--", lw=0.8)


def draw_fracture(ax, sample, failures, motion, t):
    cores = sample["cores"]
    pid = sample["particle"]
    moved = motion.apply(cores, np.repeat(pid[:, None], 3, axis=1), t)
    ax.add_collection(PolyCollection(moved, facecolor="0.85", edgecolor="0.7", lw=0.3))
    v, e, et = sample["vertices"], sample["edges"], sample["edge_triangles"]

    def segments(idx):
        ends = v[e[idx]]                                   # n x 2 ends x 2
        if not motion.ok:
            return ends
        out = np.zeros_like(ends)
        for side in (0, 1):
            tri = et[idx, side]
            have = tri >= 0
            pp = np.where(have, pid[np.maximum(tri, 0)], 0)
            m = motion.apply(ends, np.repeat(pp[:, None], 2, axis=1), t)
            out += np.where(have[:, None, None], m, 0.0)
        count = (et[idx] >= 0).sum(axis=1)[:, None, None]
        return np.where(count > 0, out / np.maximum(count, 1), ends)

    pre = np.flatnonzero(sample["precracked"] != 0)
    if pre.size:
        ax.add_collection(LineCollection(segments(pre), colors="k", lw=1.8))
    lookup = fs.edge_of_bond(sample)
    sel = failures["time"] <= t if failures is not None else np.zeros(0, bool)
    counts = {}
    for mode, colour in ((fs.TENSILE, "tab:red"), (fs.SHEAR, "tab:blue")):
        bonds = failures["bond"][sel & (failures["mode"] == mode)] if failures is not None \
            else []
        idx = np.array(sorted({lookup[int(b)] for b in bonds if int(b) in lookup}), int)
        counts[mode] = len(bonds)
        if idx.size:
            ax.add_collection(LineCollection(segments(idx), colors=colour, lw=1.6))
    draw_outline(ax, sample)
    lo, hi = v.min(axis=0), v.max(axis=0)
    pad = 0.03 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.4g} s: {counts[fs.TENSILE]} tensile (red), "
                 f"{counts[fs.SHEAR]} shear (blue)", fontsize=9)


def draw_failure_dots(ax, failures, t):
    sel = failures["time"] <= t
    for mode, colour, name in ((fs.TENSILE, "tab:red", "tensile"), (fs.SHEAR, "tab:blue",
                                                                     "shear")):
        p = failures["position"][sel & (failures["mode"] == mode)]
        ax.plot(p[:, 0], p[:, 1], ".", color=colour, label=f"{name} ({len(p)})")
    allp = failures["position"][:, :2]
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.05 * max((hi - lo).max(), 1e-12)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)                  # the same frame at every time
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title(f"t = {t:.4g} s: failure positions (no sample.h5)", fontsize=9)


def draw_speed(ax, fig, snap, geom, sample):
    t_snap, path = snap
    try:
        with h5py.File(path, "r") as f:
            u = f["velocity"][()]
    except (OSError, KeyError) as e:
        note(f"{path}: cannot read ({e}); no flow panel")
        return False
    if u.ndim != 4 or u.shape[-1] != 3:
        note(f"{path}: malformed velocity; no flow panel")
        return False
    origin, h = geom                                       # origin as (z, y, x)
    nz, ny, nx = u.shape[:3]
    k = nz // 2
    if sample is not None and "z0" in sample["attrs"] and "thickness" in sample["attrs"]:
        zmid = float(sample["attrs"]["z0"]) + 0.5 * float(sample["attrs"]["thickness"])
        k = int(np.clip(round((zmid - origin[0]) / h - 0.5), 0, nz - 1))
    speed = np.hypot(u[k, :, :, 0], u[k, :, :, 1])
    extent = (origin[2], origin[2] + nx * h, origin[1], origin[1] + ny * h)
    im = ax.imshow(speed, origin="lower", extent=extent, cmap="viridis", interpolation="nearest")
    fig.colorbar(im, ax=ax, label="|u| in plane (m/s)", shrink=0.8)
    if sample is not None:
        draw_outline(ax, sample)
        ax.set_xlim(*extent[:2])
        ax.set_ylim(*extent[2:])
    ax.set_aspect("equal")
    ax.set_title(f"flow speed, t = {t_snap:.4g} s, z = {origin[0] + (k + 0.5) * h:.4g} m",
                 fontsize=9)
    return True


def default_times(failures, out_dir):
    if failures is not None and failures["time"].size:
        first, last = float(failures["time"][0]), float(failures["time"][-1])
        return sorted(set(np.linspace(first, last, 4).tolist()))
    end = run_end(out_dir)
    if end is None:
        return []
    return [end * (i + 1) / 4 for i in range(4)]


def run_end(out_dir):
    import json
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            return float(json.load(f)["simulated_time"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    for name in ("particles.h5", "probes.h5"):
        try:
            with h5py.File(os.path.join(out_dir, name), "r") as f:
                if f["time"].shape[0]:
                    return float(f["time"][-1])
        except (OSError, KeyError):
            continue
    return None


def plot_fractures(out_dir, plots, sample, failures, times):
    broke = failures is not None and failures["time"].size > 0
    snaps, geom = fluid_snapshots(out_dir)
    if sample is None and not broke and not snaps:
        note("no sample.h5, no failure and no fluid snapshot; fracture_<t>.png skipped")
        return []
    if times is None:
        times = default_times(failures, out_dir)
    if not times:
        note("no time to draw (no failure, no run end known); fracture_<t>.png skipped")
        return []
    motion = Motion(out_dir, sample)
    written = []
    for t in times:
        snap = nearest_snapshot(snaps, t)
        solid = sample is not None or broke
        if not solid and snap is None:
            note(f"t = {t:.6g} s: no fluid snapshot near it and nothing solid to draw; skipped")
            continue
        n = int(solid) + int(snap is not None)
        fig, axes = plt.subplots(1, n, figsize=(6.5 * n, 5.5), squeeze=False)
        if sample is not None:
            draw_fracture(axes[0, 0], sample, failures, motion, t)
        elif broke:
            draw_failure_dots(axes[0, 0], failures, t)
        if snap and not draw_speed(axes[0, n - 1], fig, snap, geom, sample):
            axes[0, n - 1].set_axis_off()
        for ax in axes[0]:
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
        written.append(save(fig, plots, f"fracture_{t:.6g}.png"))
    return written


def main(argv=None):
    p = fs.doc_parser(__doc__)
    p.add_argument("out", metavar="OUT", help="run directory")
    p.add_argument("--times", type=float, nargs="+", metavar="T", help="fracture plot times, s")
    p.add_argument("--compare", metavar="OTHER_OUT", help="second run for probe_pressure.png")
    p.add_argument("--weibull-m", type=float, help="Weibull shape for thresholds.png")
    p.add_argument("--weibull-scale", type=float, help="Weibull scale for thresholds.png")
    p.add_argument("--outlet", choices=fs.OUTLETS, default="x_high",
                   help="outlet side for the breakthrough mark (default x_high)")
    args = p.parse_args(argv)
    if not os.path.isdir(args.out):
        print(f"plot_hydrofrac: {args.out}: no such run directory", file=sys.stderr)
        return 2
    if args.weibull_m is not None and not args.weibull_m > 0 or \
            args.weibull_scale is not None and not args.weibull_scale > 0:
        print("plot_hydrofrac: --weibull-m and --weibull-scale must be > 0", file=sys.stderr)
        return 2
    plots = os.path.join(args.out, "plots")
    os.makedirs(plots, exist_ok=True)
    failures = try_load(fs.load_failures, os.path.join(args.out, "failures.h5"))
    sample = try_load(fs.load_sample, os.path.join(args.out, "sample.h5"))
    t_bt = breakthrough_time(failures, sample, args.outlet)
    written = plot_probe_pressure(args.out, plots, args.compare, t_bt)
    written += plot_fractures(args.out, plots, sample, failures, args.times)
    written += plot_failures_vs_time(failures, plots, t_bt)
    written += plot_thresholds(sample, plots, args.weibull_m, args.weibull_scale)
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
