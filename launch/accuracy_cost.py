#!/usr/bin/python3
"""Helpers of launch/accuracy_cost.sh (run with Debian's /usr/bin/python3: h5py, matplotlib).

  accuracy_cost.py variant BASE.toml OUT.toml section.key=value ...   write a scene variant
  accuracy_cost.py measure KIND RUN_DIR        print the measured quantity of one run
  accuracy_cost.py report RESULTS.tsv OUT_DIR  write accuracy_cost.{csv,md,png}

KIND is "umax" (largest settling speed of the sphere, m/s), "re" (terminal Reynolds number of
the Strack & Cook sphere), "kiss" (kissing time of the two spheres) or "step" (wall s per
simulated s of the coupled steps, start-up left out). RESULTS.tsv has one line per run:
benchmark, setting, status, wall_s, simulated_s, value, reason. The report also reads
OUT_DIR/channels.csv (porefrac_channel_accuracy) when it is there.
"""
import csv
import math
import re
import sys


def set_key(text, section, key, value):
    """Sets key = value inside [section] (adding it when missing); keeps comments elsewhere."""
    lines = text.split("\n")
    start = next(i for i, l in enumerate(lines) if l.strip() == f"[{section}]")
    end = next((i for i in range(start + 1, len(lines)) if lines[i].lstrip().startswith("[")),
               len(lines))
    pat = re.compile(rf"^\s*{re.escape(key)}\s*=")
    for i in range(start + 1, end):
        if pat.match(lines[i]):
            lines[i] = f"{key} = {value}"
            return "\n".join(lines)
    lines.insert(start + 1, f"{key} = {value}")
    return "\n".join(lines)


def variant(base, out, assignments):
    text = open(base).read()
    for a in assignments:
        lhs, value = a.split("=", 1)
        section, key = lhs.rsplit(".", 1)
        text = set_key(text, section, key, value)
    open(out, "w").write(text)


def particles(run_dir):
    import h5py
    with h5py.File(f"{run_dir}/particles.h5", "r") as f:
        return f["time"][:], f["position"][:], f["velocity"][:]


def terminal_re(run_dir, d=2.4e-3, nu=1e-5, z_lo=0.014, z_hi=0.026):
    """Re = |u_z| d / nu, u_z averaged while the centre is between z_lo and z_hi (m): past the
    lateral oscillation, more than 4 d above the floor (as tests/coupled does)."""
    _, x, v = particles(run_dir)
    sel = (x[:, 0, 2] >= z_lo) & (x[:, 0, 2] <= z_hi)
    return abs(v[sel, 0, 2].mean()) * d / nu if sel.any() else math.nan


def largest_speed(run_dir):
    """Largest settling speed -v_z of particle 0 over the run, m/s (ten Cate's u_max)."""
    _, _, v = particles(run_dir)
    return float((-v[:, 0, 2]).max())


def kissing_time(run_dir, radius=0.83e-3, gap=0.05):
    """First time the surface gap falls to `gap` radii (NaN if it never does), as tests/coupled."""
    t, x, _ = particles(run_dir)
    dist = ((x[:, 0, :] - x[:, 1, :]) ** 2).sum(axis=1) ** 0.5
    close = dist <= (2 + gap) * radius
    return float(t[close.argmax()]) if close.any() else math.nan


def step_cost(run_dir):
    """Wall s per simulated s of the coupled steps: the fluid's compute and wait per step (the
    coupled step's length, start-up left out) over dt."""
    import json
    with open(f"{run_dir}/summary.json") as f:
        s = json.load(f)
    fluid = s["processes"]["fluid"]
    return (fluid["compute_s"] + fluid["wait_s"]) / s["steps_completed"] / s["dt"]


def read_channels(path):
    """Rows of porefrac_channel_accuracy's CSV; [] when the file is missing."""
    try:
        with open(path) as f:
            return list(csv.DictReader(f))
    except FileNotFoundError:
        return []


def channel_table(channels):
    """{(collision, tau): {w: worst |error| over the face offsets}} of the open channels."""
    worst = {}
    for r in channels:
        if r["kind"] != "open":
            continue
        cell = worst.setdefault((r["collision"], float(r["tau"])), {})
        w = int(r["size"])
        cell[w] = max(cell.get(w, 0.0), abs(float(r["error"])))
    return worst


def smallest_width(errors, target):
    """The fewest cells across from which every wider channel keeps within target (None)."""
    ok = None
    for w in sorted(errors, reverse=True):
        if errors[w] > target:
            break
        ok = w
    return ok


def hydrofrac_cost(rows, w):
    """Wall s per simulated ms of the seed's scene at w cells across a channel: measured,
    interpolated in log-log between the measured widths around it, or scaled as w^5 (cells as
    w^3, steps as w^2 at fixed tau) from the nearest measured width."""
    measured = {int(r["setting"][1:]): r["value"] / 1000 for r in rows
                if r["benchmark"] == "hydrofrac" and r["status"] == "ok"}
    if not measured:
        return math.nan, ""
    if w in measured:
        return measured[w], "measured"
    below = [m for m in measured if m < w]
    above = [m for m in measured if m > w]
    if below and above:
        lo, hi = max(below), min(above)
        s = math.log(w / lo) / math.log(hi / lo)
        return measured[lo] * (measured[hi] / measured[lo]) ** s, f"interpolated, w = {lo}, {hi}"
    near = min(measured, key=lambda m: abs(m - w))
    return measured[near] * (w / near) ** 5, f"scaled from w = {near}"


def write_choices(f, rows, channels):
    """The cheapest setting for each target accuracy (10, 5, 1 %)."""
    targets = (10.0, 5.0, 1.0)
    f.write("\n### Cheapest setting per target\n\n")
    f.write("Settling sphere (ten Cate E3, against the measurement):\n\n")
    f.write("| target | setting | error % | wall s per simulated s |\n|---|---|---|---|\n")
    for t in targets:
        ok = [r for r in rows if r["benchmark"] == "ten_cate" and r["error_pct"] <= t]
        best = min(ok, key=lambda r: r["cost_per_sim_s"]) if ok else None
        f.write(f"| {t:g} % | {best['setting']} | {best['error_pct']:.2f} | "
                f"{best['cost_per_sim_s']:.1f} |\n" if best else f"| {t:g} % | none measured | | |\n")
    worst = channel_table(channels)
    if not worst:
        return
    f.write("\nHydrofracturing channels at the seed's tau = 0.55 (open-channel flux against the "
            "cubic law, worst over the face offsets; cost of the seed's scene at that "
            "resolution):\n\n")
    f.write("| target | collision | cells across | worst error % | wall s per simulated ms |\n")
    f.write("|---|---|---|---|---|\n")
    for t in targets:
        for (coll, tau), errs in sorted(worst.items()):
            if abs(tau - 0.55) > 1e-9:
                continue
            w = smallest_width(errs, t / 100)
            if w is None:
                f.write(f"| {t:g} % | {coll} | none up to {max(errs)} | | |\n")
                continue
            cost, how = hydrofrac_cost(rows, w)
            f.write(f"| {t:g} % | {coll} | {w} | {100 * errs[w]:.1f} | "
                    f"{cost:.0f} ({how}) |\n" if how else f"| {t:g} % | {coll} | {w} | "
                    f"{100 * errs[w]:.1f} | |\n")


def write_channels(f, channels):
    worst = channel_table(channels)
    if not worst:
        return
    widths = sorted({w for errs in worst.values() for w in errs})
    f.write("\n### Hydrofracturing channels\n\nOpen channel between two fixed grains, "
            "worst |flux / cubic law - 1| over faces 0, 0.25 and 0.5 cells off the cell "
            "faces, in %:\n\n")
    f.write("| collision | tau | " + " | ".join(f"w = {w}" for w in widths) + " |\n")
    f.write("|---|---|" + "---|" * len(widths) + "\n")
    for (coll, tau), errs in sorted(worst.items()):
        f.write(f"| {coll} | {tau:.2f} | " +
                " | ".join(f"{100 * errs[w]:.1f}" if w in errs else "" for w in widths) + " |\n")
    net = [r for r in channels if r["kind"] == "network"]
    if net:
        f.write("\nIntact sample of fixed grains (60 x 40 cells, channels 4 cells wide) against "
                "its Kirchhoff network of Brinkman slots, flow / network - 1 in %:\n\n")
        f.write("| collision | tau | channel gamma | error % |\n|---|---|---|---|\n")
        for r in net:
            f.write(f"| {r['collision']} | {float(r['tau']):.2f} | {r['size']} | "
                    f"{100 * float(r['error']):+.1f} |\n")


def read_results(path):
    rows = []
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            bench, setting, status, wall, sim, value, reason = (line.rstrip("\n").split("\t") +
                                                                [""] * 7)[:7]
            rows.append(dict(benchmark=bench, setting=setting, status=status,
                             wall_s=float(wall) if wall else math.nan,
                             simulated_s=float(sim) if sim else math.nan,
                             value=float(value) if value else math.nan, reason=reason))
    return rows


def pareto(points):
    """Indices of the (time, error) points no other point beats in both."""
    front, best = [], math.inf
    for i in sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1])):
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def report(results, out_dir):
    rows = read_results(results)
    # ten Cate: the largest settling speed measured in the box (experiment E3); DKT: the
    # kissing time of this code's finest run, the "reference" setting (self-consistency).
    from ten_cate import read_data  # imports this module: not at the top
    refs = {"ten_cate": read_data()["E3"]["u_max"]}
    for r in rows:
        if r["setting"].startswith("reference") and r["status"] == "ok":
            refs[r["benchmark"]] = r["value"]
    for r in rows:
        ref = refs.get(r["benchmark"], math.nan)
        ok = r["status"] == "ok" and not math.isnan(r["value"])
        r["reference"] = ref
        r["error_pct"] = abs(r["value"] - ref) / abs(ref) * 100 if ok else math.nan
        r["cost_per_sim_s"] = r["wall_s"] / r["simulated_s"] if ok else math.nan
        if r["benchmark"] == "hydrofrac" and ok:  # its value is the cost, start-up left out
            r["cost_per_sim_s"] = r["value"]
    fields = ["benchmark", "setting", "status", "value", "reference", "error_pct", "wall_s",
              "cost_per_sim_s", "reason"]
    with open(f"{out_dir}/accuracy_cost.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    with open(f"{out_dir}/accuracy_cost.md", "w") as f:
        f.write("| benchmark | setting | status | value | error % | wall s | wall s per simulated s |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for r in rows:
            if r["status"] == "ok" and r["benchmark"] == "hydrofrac":
                f.write(f"| {r['benchmark']} | {r['setting']} | ok | | | {r['wall_s']:.1f} | "
                        f"{r['cost_per_sim_s']:.0f} |\n")
            elif r["status"] == "ok":
                f.write(f"| {r['benchmark']} | {r['setting']} | ok | {r['value']:.4g} | "
                        f"{r['error_pct']:.2f} | {r['wall_s']:.1f} | {r['cost_per_sim_s']:.1f} |\n")
            else:
                f.write(f"| {r['benchmark']} | {r['setting']} | {r['status']}: {r['reason']} "
                        f"| | | {r['wall_s']:.1f} | |\n")
        channels = read_channels(f"{out_dir}/channels.csv")
        write_channels(f, channels)
        write_choices(f, rows, channels)
    plot(rows, f"{out_dir}/accuracy_cost.png")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for bench, marker in (("ten_cate", "o"), ("dkt", "s")):
        pts = [r for r in rows if r["benchmark"] == bench and r["error_pct"] > 0
               and not r["setting"].startswith("reference")]
        if not pts:
            continue
        xy = [(r["wall_s"], r["error_pct"]) for r in pts]
        ax.scatter(*zip(*xy), marker=marker, label=bench)
        for r in pts:
            ax.annotate(r["setting"], (r["wall_s"], r["error_pct"]), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        front = [xy[i] for i in pareto(xy)]
        ax.plot(*zip(*front), "--", lw=1, label=f"{bench} Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time (s, 2 cores)")
    ax.set_ylabel("error against the reference (%): ten Cate measured, DKT this code's d = 12")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "variant":
        variant(sys.argv[2], sys.argv[3], sys.argv[4:])
    elif cmd == "measure":
        kind, run_dir = sys.argv[2], sys.argv[3]
        measure = {"umax": largest_speed, "re": terminal_re, "kiss": kissing_time,
                   "step": step_cost}[kind]
        print(f"{measure(run_dir):.6g}")
    elif cmd == "report":
        report(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
