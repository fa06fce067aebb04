#!/usr/bin/env python3
"""docs/performance.md's scale table and docs/performance.png from bench_scale's JSON output.

    build/bench_scale --benchmark_out=bench_scale.json --benchmark_out_format=json
    /usr/bin/python3 scripts/scale_report.py bench_scale.json \\
        --table scale-table.md --figure docs/performance.png

Use Debian's /usr/bin/python3 (python3-matplotlib). Every number comes from the JSON file.
"""
import argparse
import json
import re
from collections import defaultdict

PHASES = [  # (benchmark prefix, label)
    ("BM_DelaunayTriangulation", "floor: CGAL's Delaunay triangulation of the threats"),
    ("BM_ColdPlan/paper", "full plan, paper method (roadmap, edge costs, plan; nothing built before)"),
    ("BM_ColdPlan/paper_when_reached", "the same, edges costed when reached (`uavsim plan`)"),
    ("BM_ColdPlanLocal/at_build", "full plan of a 566 km leg mid-field, edges costed at the build"),
    ("BM_ColdPlanLocal/when_reached", "the same leg, edges costed when reached"),
    ("BM_ColdPlan/refined", "full plan, refined method (its corridor graph; no roadmap edge costed)"),
    ("BM_RoadmapWithEdgeCosts", "roadmap + edge costs"),
    ("BM_VoronoiDiagramOnly", "of which: Voronoi roadmap (CGAL)"),
    ("BM_ThreatSumsOnly", "of which: threat sums (grids above 1,000 threats)"),
    ("BM_ThreatIndexOnly", "of which: threat index"),
    ("BM_EdgeCostsOnly", "of which: edge costs, on one thread (the build shares them out)"),
    ("BM_Plan/paper", "plan, paper method"),
    ("BM_Plan/refined", "plan, refined method"),
    ("BM_ReplanAfterTargetMove/paper", "replan after a target move, paper"),
    ("BM_ReplanAfterTargetMove/refined", "replan after a target move, refined"),
    ("BM_PopUpRadar/update", "pop-up radar: roadmap update (in place above 1,000)"),
    ("BM_PopUpRadar/update_and_replan", "pop-up radar: update and replan, paper"),
    ("BM_LoadScenario", "load and validate the scenario (text in memory)"),
    ("BM_Frame/plain", "1024 x 1024 mission figure (scene and render)"),
    ("BM_Frame/heat", "the same with the heat layer"),
]


def load(path):
    data = json.load(open(path))
    times = defaultdict(dict)  # (phase, layout) -> radars -> ms
    for b in data["benchmarks"]:
        m = re.match(r"(.*)/radars:(\d+)/clustered:(\d)(?:/iterations:\d+)?$", b["name"])
        if not m:
            continue
        name, radars, clustered = m.group(1), int(m.group(2)), int(m.group(3))
        ms = b["real_time"] * {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
        times[(name, clustered)][radars] = ms
    return data["context"], times


def sizes_of(times):
    return sorted({n for v in times.values() for n in v})


def header(first, sizes):
    return ["| " + first + " | layout | " + " | ".join(f"{n:,}" for n in sizes) + " |",
            "|---|---|" + "---:|" * len(sizes)]


def line(label, clustered, sizes, value):
    """One table row: value(n) at each size, '-' where it is None."""
    cells = [f"{v:.3g}" if (v := value(n)) is not None else "-" for n in sizes]
    return f"| {label} | {'clustered' if clustered else 'uniform'} | " + " | ".join(cells) + " |"


def table(times):
    sizes = sizes_of(times)
    out = header("phase", sizes)
    for prefix, label in PHASES:
        for clustered in (0, 1):
            row = times.get((prefix, clustered))
            if not row:
                continue
            out.append(line(label, clustered, sizes, row.get))
            if prefix == "BM_DelaunayTriangulation":  # the full plan's target, from this floor
                out.append(line("target of the full plan: 1.5 x the floor + 10 ms", clustered, sizes,
                                lambda n: 1.5 * row[n] + 10.0 if n in row else None))
    return "\n".join(out) + "\n"


# Phases stated against the floor: each one's median over the triangulation's median, both of
# the same run and the same field.
RATIO_PHASES = [
    ("BM_ColdPlan/paper", "full plan, paper method"),
    ("BM_ColdPlan/paper_when_reached", "the same, edges costed when reached"),
    ("BM_ColdPlanLocal/when_reached", "full plan of a 566 km leg, costed when reached"),
    ("BM_ColdPlan/refined", "full plan, refined method"),
    ("BM_RoadmapWithEdgeCosts", "roadmap + edge costs"),
    ("BM_VoronoiDiagramOnly", "Voronoi roadmap (CGAL)"),
    ("BM_ThreatSumsOnly", "threat sums"),
]


def ratio_table(times):
    """Each cold phase in times CGAL's triangulation of the same points."""
    sizes = sizes_of(times)
    out = header("x the triangulation", sizes)
    for prefix, label in RATIO_PHASES:
        for clustered in (0, 1):
            row, floor = times.get((prefix, clustered)), times.get(("BM_DelaunayTriangulation", clustered))
            if not row or not floor:
                continue
            out.append(line(label, clustered, sizes,
                            lambda n: row[n] / floor[n] if n in row and n in floor else None))
    return "\n".join(out) + "\n"


def runs_table(runs):
    """Whole commands on scale scenarios (scale_scenario): wall time and peak memory."""
    out = ["| command (uniform field, three moving targets) | radars | threats | wall time (s) | peak memory (MB) |",
           "|---|---:|---:|---:|---:|"]
    for r in runs:
        out.append(f"| `{r['command']}` | {r['radars']:,} | {r['threats']:,} | {r['wall_s']:.2f} | "
                   f"{r['peak_kb'] / 1024:.0f} |")
    return "\n".join(out) + "\n"


def figure(times, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 7.6), sharey=True)
    for ax, clustered in zip(axes, (0, 1)):
        styles = ["-", "o-", "o:", "d-", "d:", "s-", "o--", "s--", "^--", "v:", "D-", "x-", "<-.",
                  ">-.", "P-", "*--", "h:", "1-", "2--", "3:"]
        colours = plt.get_cmap("tab20").colors  # 20 distinct colours: no two phases share one
        for i, ((prefix, label), style) in enumerate(zip(PHASES, styles)):
            row = times.get((prefix, clustered))
            if not row:
                continue
            ns = sorted(row)
            floor = prefix == "BM_DelaunayTriangulation"  # the floor: thick, grey, behind
            ax.plot(ns, [max(row[n], 1e-4) for n in ns], style, label=label, ms=4,
                    lw=4.0 if floor else 1.2, color="#bbbbbb" if floor else colours[(2 * i) % 20 + (i // 10)],
                    zorder=1 if floor else 2)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("radars (plus a quarter as many SAM sites)")
        ax.set_title("uniform fields" if clustered == 0 else "clustered fields", fontsize=10)
        ax.grid(True, which="major", color="#dddddd")
    axes[0].set_ylabel("wall time (ms), median")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle("bench_scale: time against threat count, each phase (2 cores)", fontsize=11)
    fig.tight_layout(rect=(0, 0.3, 1, 1))
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--table")
    ap.add_argument("--figure")
    ap.add_argument("--update-doc", help="replace the table between the scale-table markers here")
    ap.add_argument("--runs", help="scripts/bench-scale.sh's whole-run timings (JSON)")
    args = ap.parse_args()
    context, times = load(args.results)
    text = table(times)
    if args.table:
        open(args.table, "w").write(text)
    else:
        print(text)
    if args.update_doc:
        doc = open(args.update_doc).read()
        begin, end = "<!-- scale-table begin -->", "<!-- scale-table end -->"
        head, rest = doc.split(begin, 1)
        _, tail = rest.split(end, 1)
        stamp = (f"Measured {context['date']} on {context['num_cpus']} cores at "
                 f"{context['mhz_per_cpu']} MHz, load average "
                 f"{', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}; "
                 "wall time in ms, Google Benchmark's median of its repetitions.\n\n")
        text += "\n" + ratio_table(times)
        if args.runs:
            text += "\n" + runs_table(json.load(open(args.runs)))
        open(args.update_doc, "w").write(head + begin + "\n" + stamp + text + end + tail)
    if args.figure:
        figure(times, args.figure)


if __name__ == "__main__":
    main()
