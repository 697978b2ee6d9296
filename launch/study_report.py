#!/usr/bin/python3
"""Aggregates a parameter study (launch/study.sh): table, statistics, the seed's figures and a
verdict on each of its trends.

usage: /usr/bin/python3 launch/study_report.py DIR

Reads DIR/runs/*/study_params.json, fracture_analysis.json and summary.json; writes
DIR/study.csv (one row per run), DIR/study.json (the rows, per-(h_s, dp) statistics, the
App. B comparison, the trends and the wall time) and DIR/plots/fig14_qm_vs_pressure.png,
fig15_shear_fraction_vs_pressure.png, appendix_b.png; prints the verdicts.

Statistics are over the "main" runs of one (h_s, dp): mean and sample standard deviation
(n - 1; null below two values) of q_m and of the shear fraction, n counting the runs where the
value exists; `missing` counts analysed runs where it is null (q_m: no branching fracture),
`failed` runs without an analysis. A run's status: ok (analysed), failed (the simulation
failed or never ran), no_analysis (simulated, not analysed). Exit status 2 with a one-line
message when DIR holds no runs.
"""
import csv
import json
import math
import os
import sys

import numpy as np

COLUMNS = ("name", "group", "h_s", "pressure_pa", "seed", "elements", "q_m", "shear_fraction",
           "failures", "tensile", "shear", "first_break_time", "breakthrough_time",
           "isolated_cracks", "branches", "status", "elements_reached")
SEED_APPENDIX_B = {0.23: 53.33, 0.04: 25.0}  # shear %, seed App. B at 240 kPa
FIGS = ("fig14_qm_vs_pressure.png", "fig15_shear_fraction_vs_pressure.png", "appendix_b.png")


def _read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _num(x):
    return float(x) if isinstance(x, (int, float)) and math.isfinite(x) else None


def load_row(run_dir):
    p = _read_json(os.path.join(run_dir, "study_params.json")) or {}
    a = _read_json(os.path.join(run_dir, "fracture_analysis.json"))
    s = _read_json(os.path.join(run_dir, "summary.json"))
    row = {k: p.get(k) for k in ("group", "h_s", "pressure_pa", "seed", "elements",
                                 "lattice_factor")}
    row["name"] = os.path.basename(run_dir)
    f = (a or {}).get("failures") or {}
    row.update(q_m=_num((a or {}).get("q_m")), shear_fraction=_num(f.get("shear_fraction")),
               failures=f.get("total"), tensile=f.get("tensile"), shear=f.get("shear"))
    for k in ("first_break_time", "breakthrough_time", "isolated_cracks", "branches"):
        row[k] = (a or {}).get(k)
    ok = isinstance(s, dict) and s.get("status") == "ok"
    row["status"] = "ok" if a is not None else ("no_analysis" if ok else "failed")
    sample = ((s or {}).get("fracture") or {}).get("sample") or {}
    row["elements_reached"] = sample.get("elements")
    return row


def load_rows(study_dir):
    runs = os.path.join(study_dir, "runs")
    names = sorted(os.listdir(runs)) if os.path.isdir(runs) else []
    return [load_row(os.path.join(runs, n)) for n in names
            if os.path.isfile(os.path.join(runs, n, "study_params.json"))]


def stats(rows, key):
    vals = [r[key] for r in rows if r["status"] == "ok" and r[key] is not None]
    n = len(vals)
    return {"mean": float(np.mean(vals)) if n else None,
            "std": float(np.std(vals, ddof=1)) if n > 1 else None, "n": n,
            "missing": sum(1 for r in rows if r["status"] == "ok" and r[key] is None),
            "failed": sum(1 for r in rows if r["status"] != "ok")}


def cell_stats(rows):
    main = [r for r in rows if r["group"] == "main"]
    cells = sorted({(r["h_s"], r["pressure_pa"]) for r in main}, key=lambda c: (-c[0], c[1]))
    out = []
    for h, p in cells:
        sel = [r for r in main if (r["h_s"], r["pressure_pa"]) == (h, p)]
        out.append({"h_s": h, "pressure_pa": p, "runs": len(sel), "q_m": stats(sel, "q_m"),
                    "shear_fraction": stats(sel, "shear_fraction")})
    return out


def _pairs(rows, group):
    """(run of `group`, the main run of the same h_s, dp and seed or None), by h_s down."""
    for f in sorted((r for r in rows if r["group"] == group), key=lambda r: -r["h_s"]):
        yield f, next((r for r in rows if r["group"] == "main" and (r["h_s"], r["pressure_pa"],
                       r["seed"]) == (f["h_s"], f["pressure_pa"], f["seed"])), None)


def appendix_b(rows):
    """The fine runs beside the coarse main run of the same h_s, dp and seed."""
    return [{"h_s": f["h_s"], "pressure_pa": f["pressure_pa"], "seed": f["seed"],
             "fine": _pick(f), "coarse": _pick(c) if c else None,
             "seed_shear_percent": SEED_APPENDIX_B.get(f["h_s"])}
            for f, c in _pairs(rows, "appendix_b")]


def resolution(rows):
    """The coarser-lattice runs beside the main run they copy (a self-consistency check)."""
    return [{"h_s": f["h_s"], "pressure_pa": f["pressure_pa"], "seed": f["seed"],
             "lattice_factor": f.get("lattice_factor"), "other_lattice": _pick(f),
             "base_lattice": _pick(c) if c else None}
            for f, c in _pairs(rows, "resolution")]


def resolution_lines(res):
    if not res:
        return []
    lines = ["(4) lattice resolution (self-consistency, no published value): base dx vs "
             f"{res[0]['lattice_factor'] or 2:g} dx"]
    for a in res:
        b, c = a["base_lattice"], a["other_lattice"]
        lines.append(f"    h_s {a['h_s']:g}, {a['pressure_pa'] / 1e3:g} kPa: q_m {_qm(b)} vs "
                     f"{_qm(c)}, shear {_pct(b)} vs {_pct(c)}, failures "
                     f"{b['failures'] if b else 'n/a'} vs {c['failures']}")
    return lines


def _pct(r):
    return f"{100 * r['shear_fraction']:.3g} %" if r and r["shear_fraction"] is not None \
        else "n/a"


def _qm(r):
    return f"{r['q_m']:.3g}" if r and r["q_m"] is not None else "n/a"


def _pick(r):
    return {k: r[k] for k in ("name", "elements", "elements_reached", "q_m", "shear_fraction",
                              "failures", "status")}


def _fmt(s, scale=1.0, unit=""):
    if s["mean"] is None:
        return f"n/a (n=0, {s['missing']} null, {s['failed']} failed)"
    std = f" ± {s['std'] * scale:.3g}" if s["std"] is not None else ""
    extra = "".join(f", {s[k]} {k}" for k in ("missing", "failed") if s[k])
    return f"{s['mean'] * scale:.3g}{std}{unit} (n={s['n']}{extra})"


def welch_p(a, b):
    """Two-sided p-value of Welch's t-test that the two cells' means are equal (None below two
    runs in either, or with no spread at all)."""
    if not (a and b) or a["std"] is None or b["std"] is None:
        return None
    if a["std"] == 0.0 and b["std"] == 0.0:
        return None
    from scipy import stats as st
    return float(st.ttest_ind_from_stats(a["mean"], a["std"], a["n"], b["mean"], b["std"],
                                         b["n"], equal_var=False).pvalue)


def _compare(cells, key, hi, lo, want_hi_lower):
    """Per dp: (p, stats hi, stats lo, holds or None, Welch p-value or None)."""
    out = []
    for p in sorted({c["pressure_pa"] for c in cells}):
        a = next((c[key] for c in cells if c["h_s"] == hi and c["pressure_pa"] == p), None)
        b = next((c[key] for c in cells if c["h_s"] == lo and c["pressure_pa"] == p), None)
        holds = None
        if a and b and a["mean"] is not None and b["mean"] is not None:
            holds = a["mean"] < b["mean"] if want_hi_lower else a["mean"] > b["mean"]
        out.append((p, a, b, holds, welch_p(a, b) if holds is not None else None))
    return out


def _significance(pv):
    if pv is None:
        return ""
    return f" (Welch p = {pv:.2g}{', significant at 5 %' if pv < 0.05 else ''})"


def _overall(comp):
    judged = [h for _, _, _, h, _ in comp if h is not None]
    if not judged:
        return "UNDETERMINED (no values)"
    word = "HOLDS" if all(judged) else "DOES NOT HOLD"
    significant = sum(1 for *_, h, pv in comp if h and pv is not None and pv < 0.05)
    return f"{word} (at {sum(judged)} of {len(judged)} dp with values" + (
        f"; {len(comp) - len(judged)} dp without" if len(judged) < len(comp) else "") + (
        f"; Welch p < 0.05 at {significant} of the {sum(judged)})")


def slope(rows, h):
    """Least-squares slope of the shear fraction (%) against dp (per 100 kPa) over the runs,
    the number of runs, and the two-sided p-value that the slope is 0 (None below 3 runs)."""
    pts = [(r["pressure_pa"] / 1e5, 100 * r["shear_fraction"]) for r in rows
           if r["group"] == "main" and r["h_s"] == h and r["status"] == "ok"
           and r["shear_fraction"] is not None]
    if len({x for x, _ in pts}) < 2:
        return None, len(pts), None
    x, y = np.array(pts).T
    dx = x - x.mean()  # centred sums: an exactly flat series gives exactly 0
    b = float(dx @ (y - y.mean()) / (dx @ dx))
    pv = None
    if len(pts) > 2:
        from scipy import stats as st
        resid = y - y.mean() - b * dx
        dof = len(pts) - 2
        se = float(np.sqrt(resid @ resid / dof / (dx @ dx)))
        pv = float(2 * st.t.sf(abs(b) / se, dof)) if se > 0 else (0.0 if b else 1.0)
    return b, len(pts), pv


def trends(rows, cells, appb):
    lines, doc = [], {}
    hs = sorted({c["h_s"] for c in cells})
    if len(hs) < 2:
        return ["trends: need two h_s values in the main runs"], {}
    lo, hi = hs[0], hs[-1]
    checks = (("q_m", True, "qm_lower_for_higher_hs", (1.0, ""),
               f"(1) q_m(h_s {hi:g}) < q_m(h_s {lo:g}) at every dp"),
              ("shear_fraction", False, "shear_higher_for_higher_hs", (100, " %"),
               f"(2) shear fraction higher for h_s {hi:g}"))
    for key, hi_lower, name, unit, title in checks:
        comp = _compare(cells, key, hi, lo, hi_lower)
        doc[name] = [{"pressure_pa": p, "holds": h, "welch_p": pv} for p, _, _, h, pv in comp]
        lines.append(f"{title}: {_overall(comp)}")
        for p, a, b, h, pv in comp:
            verdict = "holds" if h else "undetermined" if h is None else "does not hold"
            lines.append(f"    {p / 1e3:g} kPa: {_fmt(a, *unit) if a else 'n/a'} vs "
                         f"{_fmt(b, *unit) if b else 'n/a'} -> {verdict}{_significance(pv)}")
    doc["shear_slope_percent_per_100kpa"] = {}
    doc["shear_slope_p"] = {}
    for h in (hi, lo):
        s, n, pv = slope(rows, h)
        doc["shear_slope_percent_per_100kpa"][str(h)] = s
        doc["shear_slope_p"][str(h)] = pv
        lines.append(f"    rising with dp, h_s {h:g}: " + (
            f"slope {s:+.3g} % per 100 kPa over {n} runs -> "
            f"{'rises' if s > 0 else 'does not rise'}"
            + (f" (p = {pv:.2g} that it is flat)" if pv is not None else "")
            if s is not None else f"undetermined ({n} runs)"))
    lines.append("(3) App. B, seed at 240 kPa: shear 53.33 % (h_s 0.23) vs 25 % (h_s 0.04)")
    for a in appb:
        f, c = a["fine"], a["coarse"]
        lines.append(f"    h_s {a['h_s']:g}, {a['pressure_pa'] / 1e3:g} kPa: fine "
                     f"({f['elements_reached'] or f['elements']} el.) shear {_pct(f)}, q_m "
                     f"{_qm(f)}; coarse shear {_pct(c)}, q_m {_qm(c)}")
    fine = {a["h_s"]: a["fine"]["shear_fraction"] for a in appb}
    if fine.get(hi) is not None and fine.get(lo) is not None:
        holds = fine[hi] > fine[lo]
        doc["appendix_b_shear_higher_for_higher_hs"] = holds
        lines.append(f"    fine sample: shear higher for h_s {hi:g}: "
                     f"{'HOLDS' if holds else 'DOES NOT HOLD'}")
    else:
        lines.append("    fine sample: UNDETERMINED (a fine run has no shear fraction)")
    return lines, doc


def wall_time(study_dir):
    """From DIR/joblog.tsv (None without one): the time during which some job ran (the union
    of the jobs' intervals, so the pauses between resumed invocations do not count) and the
    sum of the JobRuntime column."""
    try:
        with open(os.path.join(study_dir, "joblog.tsv")) as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        t = [(float(r["Starttime"]), float(r["JobRuntime"])) for r in rows]
    except (OSError, KeyError, ValueError, TypeError):
        return None
    if not t:
        return None
    busy, end = 0.0, -math.inf
    for s, d in sorted(t):
        busy += max(0.0, s + d - max(s, end))
        end = max(end, s + d)
    return {"jobs": len(t), "sum_s": sum(d for _, d in t), "wall_s": busy}


def plot(study_dir, rows, cells, appb):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pdir = os.path.join(study_dir, "plots")
    os.makedirs(pdir, exist_ok=True)
    for fname, key, scale, label in ((FIGS[0], "q_m", 1, "q_m"),
                                     (FIGS[1], "shear_fraction", 100, "shear failures (%)")):
        fig, ax = plt.subplots(figsize=(5, 4))
        for i, h in enumerate(sorted({c["h_s"] for c in cells}, reverse=True)):
            off = 3.0 * (i - 0.5)  # kPa, so that equal values of the two h_s stay visible
            pts = [(c["pressure_pa"] / 1e3 + off, c[key]) for c in cells
                   if c["h_s"] == h and c[key]["mean"] is not None]
            if pts:
                ax.errorbar([p for p, _ in pts], [s["mean"] * scale for _, s in pts],
                            yerr=[(s["std"] or 0) * scale for _, s in pts], marker="o",
                            capsize=3, label=f"h_s = {h:g}", color=f"C{i}")
            runs = [(r["pressure_pa"] / 1e3 + off, r[key] * scale) for r in rows
                    if r["group"] == "main" and r["h_s"] == h and r["status"] == "ok"
                    and r[key] is not None]
            if runs:
                ax.plot(*zip(*runs), ".", color=f"C{i}", alpha=0.4)
        ax.set_xlabel("injection pressure Δp (kPa)")
        ax.set_ylabel(label)
        ax.set_title("mean ± std over seeds (dots: runs)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend()
        else:
            ax.text(0.5, 0.5, "no values", ha="center", transform=ax.transAxes)
        fig.tight_layout()
        fig.savefig(os.path.join(pdir, fname), dpi=120)
        plt.close(fig)
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.6))
    for ax, key, scale, label in ((axes[0], "q_m", 1, "q_m"),
                                  (axes[1], "shear_fraction", 100, "shear failures (%)")):
        for i, a in enumerate(appb):
            for j, which in enumerate(("coarse", "fine")):
                r = a[which]
                v = r[key] if r else None
                x = i + (j - 0.5) * 0.38
                if v is None:
                    ax.text(x, 0, "n/a", ha="center", va="bottom", fontsize=8)
                else:
                    ax.bar(x, v * scale, 0.36, color=("C0", "C1")[j],
                           label=which if i == 0 else None)
            if key == "shear_fraction" and a["seed_shear_percent"] is not None:
                ax.plot([i + 0.0, i + 0.38], [a["seed_shear_percent"]] * 2, "k--",
                        label="seed App. B" if i == 0 else None)
        ax.set_xticks(range(len(appb)), [f"h_s {a['h_s']:g}" for a in appb])
        ax.set_ylabel(label)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    p = f"{appb[0]['pressure_pa'] / 1e3:g} kPa" if appb else "no App. B runs"
    fig.suptitle(f"App. B: coarse vs fine sample, {p}")
    fig.tight_layout()
    fig.savefig(os.path.join(pdir, FIGS[2]), dpi=120)
    plt.close(fig)


def report(study_dir):
    rows = load_rows(study_dir)
    if not rows:
        return None
    cells, appb, res = cell_stats(rows), appendix_b(rows), resolution(rows)
    lines, verdict = trends(rows, cells, appb)
    lines += resolution_lines(res)
    wt = wall_time(study_dir)
    with open(os.path.join(study_dir, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow(["" if r[k] is None else r[k] for k in COLUMNS])
    failed = [r["name"] for r in rows if r["status"] != "ok"]
    doc = {"runs": [{k: r[k] for k in COLUMNS} for r in rows], "cells": cells,
           "appendix_b": appb, "resolution": res, "trends": verdict, "verdict": lines,
           "failed_runs": failed, "wall_time": wt}
    with open(os.path.join(study_dir, "study.json"), "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
    plot(study_dir, rows, cells, appb)
    ok = sum(r["status"] == "ok" for r in rows)
    print(f"study: {len(rows)} runs, {ok} analysed, {len(failed)} not"
          + (f" ({', '.join(failed)})" if failed else ""))
    if wt:
        print(f"study: wall time {wt['wall_s']:.0f} s (some run going), "
              f"{wt['sum_s']:.0f} s summed over {wt['jobs']} logged jobs")
    print("\n".join(lines))
    return doc


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0].startswith("-"):
        print("usage: study_report.py DIR", file=sys.stderr)
        return 2
    if report(argv[0]) is None:
        print(f"study_report: {os.path.join(argv[0], 'runs')} holds no run with "
              "study_params.json", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
