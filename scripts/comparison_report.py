#!/usr/bin/env python3
"""Tables and figure of docs/comparison.md from bench_compare's side file.

    build/bench_compare --results=bench_compare_results.json ...
    /usr/bin/python3 scripts/comparison_report.py bench_compare_results.json \\
        --tables docs/comparison-tables.md --figure docs/comparison.png

Run it with Debian's python3 (/usr/bin/python3, with python3-matplotlib): a python3 of its own
on the PATH may have no matplotlib. Every number comes from the side file; nothing is tuned here.

Definitions (docs/comparison.md):
- J_fine of a method on a problem: of its one plan (refined, paper, the grids), or the mean over
  the runs that found a path (OMPL's planners, which are random).
- best baseline: the least J_fine of the grids (50, 20, 10 km) and of each OMPL planner and
  budget (RRT* 0.1, 1, 5 s; BIT* and PRM* 5 s).
- time to reach: for RRT* and BIT*, the first moment a run's best path so far (each improvement
  rescored on J_fine) is within 1 % of the refined plan's J_fine; the median over the runs, or
  "-" when no run got there within its budget.
"""
import argparse
import json
import math
import statistics
import sys
from collections import defaultdict

BASELINES = ["grid50", "grid20", "grid10", "RRTstar@0.1", "RRTstar@1", "RRTstar@5",
             "BITstar@5", "PRMstar@5"]
KIND_TITLES = {
    "paper": "paper scenario (20 threats)",
    "random": "random1-3 (24 radars)",
    "dense": "dense4 (96 radars)",
    "field-sparse": "fields of 10-89 radars",
    "field-dense": "fields of 113-1000 radars",
}


def key_of(entry):
    m = entry["method"]
    if entry["budget_s"]:
        m += "@%g" % entry["budget_s"]
    return m


def load(path):
    data = json.load(open(path))
    cases = defaultdict(dict)  # (problem, k) -> method -> entry
    info = {}
    for e in data:
        cases[(e["problem"], e["k"])][key_of(e)] = e
        kind = e["kind"]
        if kind == "field":
            kind = "field-sparse" if e["radars"] < 100 else "field-dense"
        info[e["problem"]] = {"kind": kind, "radars": e["radars"], "sams": e["sams"]}
    return cases, info


def mean_j(entry):
    """(mean J_fine over the runs that found a path, fraction found, mean seconds)."""
    runs = entry["runs"]
    found = [r for r in runs if r["found"]]
    secs = statistics.mean(r["seconds"] for r in runs)
    if not found:
        return math.inf, 0.0, secs
    return statistics.mean(r["J_fine"] for r in found), len(found) / len(runs), secs


def time_to_reach(entry, target, within=0.01):
    """Median over runs of the first time within `within` (1 %) of target, or None."""
    times = []
    for r in entry["runs"]:
        t = next((t for t, j in r.get("anytime", []) if j <= (1 + within) * target), None)
        times.append(t)
    reached = [t for t in times if t is not None]
    if len(reached) * 2 <= len(times):  # not in most runs
        return None
    return statistics.median(t if t is not None else math.inf for t in times)


def fastest_to_reach(methods, refined, reach):
    """(seconds, baseline) of the first baseline to get within 1 % of refined, or (None, None).

    RRT* and BIT* by their anytime curves (the 5 s runs; the 0.1 and 1 s runs are the same
    planner stopped earlier); a grid or PRM* by its own planning time when its mean J_fine is
    within 1 %."""
    best_t, best_by = None, None
    candidates = [(reach.get(b), b) for b in ("RRTstar@5", "BITstar@5")]
    for b in ("grid50", "grid20", "grid10", "PRMstar@5"):
        if b in methods:
            j, _, secs = mean_j(methods[b])
            if j <= 1.01 * refined:
                candidates.append((secs, b))
    for t, b in candidates:
        if t is not None and (best_t is None or t < best_t):
            best_t, best_by = t, b
    return best_t, best_by


def order_key(problem):
    prefix = "".join(c for c in problem if not c.isdigit())
    digits = "".join(c for c in problem if c.isdigit())
    rank = {"paper-T": 0, "random": 1, "dense": 2, "field": 3}.get(prefix, 4)
    return (rank, int(digits) if digits else 0, problem)


def analyse(cases, info):
    rows = []
    for (problem, k), methods in sorted(cases.items(), key=lambda x: (order_key(x[0][0]), x[0][1])):
        if "refined" not in methods:
            continue
        refined, _, refined_s = mean_j(methods["refined"])
        paper = mean_j(methods["paper"])[0] if "paper" in methods else math.nan
        best, best_by = math.inf, None
        for b in BASELINES:
            if b in methods:
                j, found, _ = mean_j(methods[b])
                if j < best:
                    best, best_by = j, b
        reach = {}
        for b in ("RRTstar@5", "BITstar@5"):
            if b in methods:
                reach[b] = time_to_reach(methods[b], refined)
        fastest, fastest_by = fastest_to_reach(methods, refined, reach)
        # The stricter question: does any baseline come within 0.1 % at all in its budget?
        close = any(time_to_reach(methods[b], refined, 0.001) is not None
                    for b in ("RRTstar@5", "BITstar@5") if b in methods) or any(
            mean_j(methods[b])[0] <= 1.001 * refined
            for b in ("grid50", "grid20", "grid10", "PRMstar@5") if b in methods)
        rows.append({
            "problem": problem, "k": k, "kind": info[problem]["kind"],
            "radars": info[problem]["radars"], "refined": refined, "refined_ms": 1e3 * refined_s,
            "paper": paper, "best": best, "best_by": best_by,
            "ratio": refined / best if math.isfinite(best) else math.nan,
            "paper_ratio": paper / best if math.isfinite(best) else math.nan,
            "reach": reach, "methods": methods,
            "fastest": fastest, "fastest_by": fastest_by, "close": close,
            # At least this many times faster than any baseline gets within 1 %: a baseline
            # that never gets there counts at its largest budget (5 s), so it is a lower bound.
            "speedup": (fastest if fastest is not None else 5.0) * 1e3 / (1e3 * refined_s),
        })
    return rows


def fmt(v, digits=0):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:,.{digits}f}"


def tables(rows):
    out = []
    ratios = [r["ratio"] for r in rows if math.isfinite(r["ratio"])]
    times = [r["refined_ms"] for r in rows]
    out.append("| | value |")
    out.append("|---|---:|")
    out.append(f"| problems x weights | {len(rows)} |")
    out.append(f"| refined J_fine / best baseline: largest | {max(ratios):.4f} |")
    out.append(f"| refined J_fine / best baseline: median | {statistics.median(ratios):.4f} |")
    out.append(f"| refined J_fine / best baseline: smallest | {min(ratios):.4f} |")
    out.append(f"| problems where refined <= 1.01 x best | {sum(r <= 1.01 for r in ratios)} of {len(ratios)} |")
    out.append(f"| paper J_fine / best baseline: median | {statistics.median(r['paper_ratio'] for r in rows):.3f} |")
    out.append(f"| refined planning time: median | {statistics.median(times):.2f} ms |")
    out.append(f"| refined planning time: 90th percentile | {sorted(times)[int(0.9 * len(times))]:.2f} ms |")
    out.append(f"| refined planning time: largest | {max(times):.2f} ms |")
    speedups = [r["speedup"] for r in rows]
    out.append(f"| fastest baseline to within 1 % of refined / refined time: median | {statistics.median(speedups):,.0f} x (at least) |")
    out.append(f"| cases where refined is at least 100 x faster than that | {sum(s >= 100 for s in speedups)} of {len(rows)} |")
    out.append(f"| cases where no baseline gets within 1 % in 5 s | {sum(r['fastest'] is None for r in rows)} of {len(rows)} |")
    out.append(f"| cases where some baseline gets within 0.1 % in 5 s | {sum(r['close'] for r in rows)} of {len(rows)} |")
    out.append("")
    out.append("| problem | radars | k | refined J_fine | ms | best baseline | by | refined / best | paper / best | RRT* 5 s reaches it | BIT* 5 s reaches it | fastest to within 1 % | speed-up |")
    out.append("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|")
    for r in rows:
        reach = lambda b: ("not in 5 s" if r["reach"].get(b) is None else f"{r['reach'][b]:.2f} s") if b in r["reach"] else "-"
        out.append(f"| {r['problem']} | {r['radars']} | {r['k']:g} | {fmt(r['refined'], 1)} | {r['refined_ms']:.2f} | "
                   f"{fmt(r['best'], 1)} | {r['best_by']} | {r['ratio']:.4f} | {r['paper_ratio']:.3f} | "
                   f"{reach('RRTstar@5')} | {reach('BITstar@5')} | "
                   f"{'none in 5 s' if r['fastest'] is None else '%s, %.3f s' % (r['fastest_by'], r['fastest'])} | "
                   f"{'>= ' if r['fastest'] is None else ''}{r['speedup']:,.0f} x |")
    misses = [r for r in rows if r["speedup"] < 100]
    out.append("")
    out.append(f"Cases under 100 x ({len(misses)}): " + ", ".join(
        f"{r['problem']} k={r['k']:g} ({r['speedup']:.0f} x, {r['fastest_by']})" for r in misses) + ".")
    return "\n".join(out) + "\n"


def figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    styles = {
        "refined": ("o", "#D55E00", "refined", True), "paper": ("s", "#0072B2", "paper", False),
        "grid50": ("v", "#009E73", "grid A* 50 km", False),
        "grid20": ("^", "#009E73", "grid A* 20 km", False),
        "grid10": ("D", "#009E73", "grid A* 10 km", False),
        "RRTstar@0.1": ("1", "#CC79A7", "RRT* 0.1 s", False),
        "RRTstar@1": ("2", "#CC79A7", "RRT* 1 s", False),
        "RRTstar@5": ("3", "#CC79A7", "RRT* 5 s", False),
        "BITstar@5": ("x", "#56B4E9", "BIT* 5 s", False),
        "PRMstar@5": ("+", "#E69F00", "PRM* 5 s", False),
    }
    kinds = [k for k in KIND_TITLES if any(r["kind"] == k for r in rows)]
    # Two rows: the whole range, and a zoom on the last per cent or so, where the comparison with
    # the best baselines is decided.
    fig, axes = plt.subplots(2, len(kinds), figsize=(3.9 * len(kinds), 7.6), sharex="col",
                             gridspec_kw={"height_ratios": [1.0, 1.1]})
    for col, kind in enumerate(kinds):
        for row, (lo, hi) in enumerate([(0.95, 2.5), (0.97, 1.06)]):
            ax = axes[row][col]
            for m, (marker, colour, label, filled) in styles.items():
                xs, ys = [], []
                for r in rows:
                    if r["kind"] != kind or m not in r["methods"] or not math.isfinite(r["best"]):
                        continue
                    j, found, secs = mean_j(r["methods"][m])
                    if math.isfinite(j):
                        xs.append(1e3 * secs)
                        ys.append(min(j / r["best"], hi))  # clipped at the top edge
                if not xs:
                    continue
                hollow = marker in "svD^"
                ax.scatter(xs, ys, marker=marker, s=46 if filled else 26, label=label,
                           color=colour, linewidths=1.1, zorder=3 if filled else 2,
                           **({"facecolors": "none", "edgecolors": colour} if hollow else {}))
            ax.set_xscale("log")
            ax.set_ylim(lo, hi)
            ax.axhline(1.0, color="#777777", lw=0.8, zorder=1)
            ax.axhline(1.01, color="#777777", lw=0.8, ls="--", zorder=1)
            ax.grid(True, which="major", color="#eeeeee", zorder=0)
            if row == 0:
                ax.set_title(KIND_TITLES[kind], fontsize=10)
            else:
                ax.set_xlabel("planning time (ms), log scale")
        axes[0][0].set_ylabel("J_fine / best baseline (clipped at 2.5)")
        axes[1][0].set_ylabel("the same, 0.97 to 1.06")
    handles, labels = axes[0][-1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9, frameon=False)
    fig.suptitle("Every method on one yardstick: J_fine over the best baseline's (1.0; dashed "
                 "1.01), against planning time; one point per problem and k", fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="bench_compare's side file (--results=FILE)")
    ap.add_argument("--tables", help="write the markdown tables here (default: stdout)")
    ap.add_argument("--figure", help="write docs/comparison.png here")
    args = ap.parse_args()
    cases, info = load(args.results)
    rows = analyse(cases, info)
    text = tables(rows)
    if args.tables:
        open(args.tables, "w").write(text)
    else:
        sys.stdout.write(text)
    if args.figure:
        figure(rows, args.figure)


if __name__ == "__main__":
    main()
