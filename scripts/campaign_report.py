#!/usr/bin/env python3
"""The report figure of a campaign, from the results.csv that `uavsim report DIR` gathers.

    python3 scripts/campaign_report.py DIR/results.csv DIR/report.png

Panels, one row per varied parameter (each `param:` column, in the CSV's order) and a last row:
- success rate (runs with success=1 over all runs) against the parameter's values, one line
  (numeric parameter) or bar (categorical one) per method, unless the parameter is the method;
- mean cost_fine_J (J_fine of the flown track) of the successful runs against the same values;
- the k trade-off: mean length_km against mean threat_cost of the successful runs at each k,
  one curve per method, points joined in k order;
- planning_ms of every run against its threat count (radars + SAMs), per method, with the
  median per threat count as a line; log scale when the times span more than 100x.
Error bars are 95 % intervals: Wilson's for rates, +-1.96 standard errors for means.
Every number comes from the CSV; means are plain means over the runs of a group.

A campaign with team runs (a `uavs` column with values, docs/teams.md) draws, in the place of
the `param:uavs` row (whose values are whole teams), a section "by team size" against the
number of UAVs: success rate; makespan (s, or h when it exceeds 2 h) and team_total_J of the
successful runs; min_separation_km of all runs, with the separation wanted as a dashed line
when the CSV has it (a min_separation_wanted_km column, else a varied
param:team.min_separation_km). One series per varied team.allocation / team.objective (and per
method when there are several), markers at the mean and bars from the least to the largest
value (Wilson's 95 % interval for the rate). The other cost panels then show team_total_J when
no successful run has a cost_fine_J; the k trade-off and planning time, which a team's summary
does not record, are drawn from the one-UAV runs only, and left out when there are none. The
script then prints a second line naming the team panels and how many points each has. A
campaign without team runs draws as it did before these panels existed, byte for byte.

Needs matplotlib: Debian's /usr/bin/python3 with python3-matplotlib. A python3 of its own on
the PATH (pyenv, venv) without matplotlib hands over to /usr/bin/python3 when that has it.
The PNG is deterministic: the same CSV gives the same bytes (Agg, no timestamp or version in
its metadata, matplotlib's own defaults rather than the user's matplotlibrc).

Exit status: 0 written; 2 bad input (missing file, missing required column, a non-number in a
numeric column, a success that is not 0/1, no runs), with one message on stderr naming the file;
1 no matplotlib or the figure could not be written. The PNG is written to a temporary file beside it and renamed, so a failed run
never leaves half a PNG.
"""
import csv
import importlib.util
import math
import os
import statistics
import sys
import tempfile
from collections import defaultdict

PROG = "campaign_report"
REQUIRED = ["run", "scenario", "method", "k", "threats", "success", "length_km", "cost_fine_J",
            "threat_cost", "planning_ms"]
NUMERIC = ["repetition", "k", "threats", "radars", "sams", "targets", "success", "hits",
           "length_km", "cost_fine_J", "threat_cost", "min_radar_margin_km", "replans",
           "planning_ms", "sim_time_s"]
# A team's columns (results.csv has them when the campaign has team runs).
TEAM_NUMERIC = ["uavs", "uavs_lost", "makespan_s", "team_total_J", "min_separation_km",
                "arrival_spread_s", "attacks_outside_window", "min_separation_wanted_km"]
# The varied team keys whose values make one series each in the team panels.
TEAM_SERIES_KEYS = ["team.allocation", "team.objective"]
METHOD_ORDER = ["paper", "refined", "grid", "rrtstar"]
# Okabe-Ito: tell apart in colour-blind vision and in greyscale print (with the markers).
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
           "#000000"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
PARAM_LABELS = {
    "planner.k": "weight k (0 = fuel only, 1 = threat only)",
    "planner.method": "planning method",
    "generate.radars": "radars per scenario",
    "generate.sams": "SAM sites per scenario",
    "generate.targets": "targets per scenario",
    "uav.speed_km_s": "UAV speed (km/s)",
}
UNIT_SUFFIXES = [("_km_s", "km/s"), ("_km", "km"), ("_ms", "ms"), ("_s", "s"), ("_deg", "deg"),
                 ("_m", "m")]
MAX_LEVELS = 30   # a numeric parameter with more distinct values is binned
BINS = 12
MAX_CATEGORIES = 24  # a categorical parameter shows its first values only
Z95 = 1.959964


class DataError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Reading
# ---------------------------------------------------------------------------------------------
def to_number(text):
    """float of text, None when empty or not finite; ValueError when not a number."""
    text = text.strip()
    if not text:
        return None
    v = float(text)
    return v if math.isfinite(v) else None


def read_results(path):
    """(rows as dicts with numbers parsed, list of param column names)."""
    if not os.path.isfile(path):
        raise DataError("no such file")
    try:
        f = open(path, newline="", encoding="utf-8-sig")
    except OSError as e:
        raise DataError("cannot read: %s" % e.strerror)
    with f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise DataError("empty file (no header)")
        except (csv.Error, UnicodeDecodeError) as e:
            raise DataError("line 1: %s" % e)
        header = [h.strip() for h in header]
        seen = set()
        for h in header:
            if h in seen:
                raise DataError("column '%s' appears twice in the header" % h)
            seen.add(h)
        missing = [c for c in REQUIRED if c not in seen]
        if missing:
            raise DataError("missing required column%s: %s" % (
                "s" if len(missing) > 1 else "", ", ".join(missing)))
        params = [h for h in header if h.startswith("param:")]
        numeric = [c for c in NUMERIC + TEAM_NUMERIC if c in seen]
        rows = []
        try:
            for cells in reader:
                line = reader.line_num
                if not any(c.strip() for c in cells):
                    continue
                if len(cells) != len(header):
                    raise DataError("line %d: %d cells, the header has %d" % (
                        line, len(cells), len(header)))
                row = dict(zip(header, (c.strip() for c in cells)))
                for c in numeric:
                    try:
                        row[c] = to_number(row[c])
                    except ValueError:
                        raise DataError("line %d, column '%s': '%s' is not a number" % (
                            line, c, row[c]))
                if row["success"] not in (0.0, 1.0):
                    raise DataError("line %d, column 'success': '%s' is not 0 or 1" % (
                        line, cells[header.index("success")].strip()))
                if not row["method"]:
                    raise DataError("line %d, column 'method' is empty" % line)
                uavs = row.get("uavs")
                if uavs is not None and (uavs < 1 or not float(uavs).is_integer()):
                    raise DataError("line %d, column 'uavs': '%s' is not a whole number >= 1"
                                    % (line, cells[header.index("uavs")].strip()))
                rows.append(row)
        except (csv.Error, UnicodeDecodeError) as e:
            raise DataError("line %d: %s" % (reader.line_num, e))
    if not rows:
        raise DataError("no runs (only a header)")
    return rows, params


def ordered_methods(rows):
    present = []
    for r in rows:
        if r["method"] not in present:
            present.append(r["method"])
    known = [m for m in METHOD_ORDER if m in present]
    return known + sorted(m for m in present if m not in METHOD_ORDER)


class Param:
    """One varied parameter: its column, whether numeric, its levels and each row's level."""

    def __init__(self, column, rows, methods):
        self.column = column
        self.key = column[len("param:"):]
        raw = [r[column] for r in rows]
        # The method itself when it names each run's method (e.g. param:planner.method).
        self.is_method = any(raw) and all(v == r["method"] for v, r in zip(raw, rows) if v)
        values = []
        self.numeric = True
        for v in raw:
            if not v:
                values.append(None)
                continue
            try:
                x = float(v)
            except ValueError:
                self.numeric = False
                break
            if not math.isfinite(x):
                self.numeric = False
                break
            values.append(x)
        self.binned = False
        if self.numeric:
            levels = sorted(set(x for x in values if x is not None))
            if len(levels) > MAX_LEVELS:
                lo, hi = levels[0], levels[-1]
                width = (hi - lo) / BINS
                centres = [lo + (i + 0.5) * width for i in range(BINS)]

                def bin_of(x):
                    return centres[min(BINS - 1, int((x - lo) / width))]
                values = [None if x is None else bin_of(x) for x in values]
                levels = sorted(set(x for x in values if x is not None))
                self.binned = True
            self.levels = levels
            self.values = values
        else:
            self.values = [v if v else None for v in raw]
            if self.is_method:
                self.levels = [m for m in methods if m in set(self.values)]
            else:
                self.levels = []
                for v in self.values:
                    if v is not None and v not in self.levels:
                        self.levels.append(v)
        self.shown = len(self.levels)
        if not self.numeric and len(self.levels) > MAX_CATEGORIES:
            # Beyond this many bars no panel is legible: the first ones (in the CSV's order).
            self.levels = self.levels[:MAX_CATEGORIES]

    def label(self):
        text = PARAM_LABELS.get(self.key)
        if text is None:
            text = self.key
            for suffix, unit in UNIT_SUFFIXES:
                if self.key.endswith(suffix):
                    text = "%s (%s)" % (self.key, unit)
                    break
        else:
            text = "%s: %s" % (self.key, text)
        if self.binned:
            text += " [%d bins]" % BINS
        if len(self.levels) < self.shown:
            text += " [first %d of %d values]" % (len(self.levels), self.shown)
        return text


# ---------------------------------------------------------------------------------------------
# Statistics
# ---------------------------------------------------------------------------------------------
def wilson(successes, n):
    """(rate, low, high) with Wilson's 95 % interval."""
    p = successes / n
    z2 = Z95 * Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # Clamped so that rounding never puts p outside its own interval (at p = 0 or 1).
    return p, min(p, max(0.0, centre - half)), max(p, min(1.0, centre + half))


def mean_ci(xs):
    """(mean, half-width of the 95 % interval or 0 for a single value)."""
    m = statistics.fmean(xs)
    if len(xs) < 2:
        return m, 0.0
    return m, Z95 * statistics.stdev(xs) / math.sqrt(len(xs))


def fmt_level(x):
    if isinstance(x, str):
        return x
    return "%g" % x


def set_level_ticks(ax, levels):
    """Ticks at the levels themselves when they are few and far enough apart to be legible."""
    from matplotlib.ticker import MaxNLocator
    if not levels:
        return
    span = levels[-1] - levels[0]
    gaps = [b - a for a, b in zip(levels, levels[1:])]
    if len(levels) > 12 or (gaps and min(gaps) < span / 14):
        if all(float(v).is_integer() for v in levels):
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        return
    ax.set_xticks(levels)
    ax.set_xticklabels([fmt_level(v) for v in levels])


def kfmt(k):
    return "%g" % round(k, 6)


# ---------------------------------------------------------------------------------------------
# Drawing
# ---------------------------------------------------------------------------------------------
def style_axes(ax):
    ax.grid(True, color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


def panel_title(ax, letter, text):
    ax.set_title("(%s) %s" % (letter, text), loc="left", fontsize=10.5, fontweight="bold")


def draw_param_row(ax_rate, ax_cost, param, rows, methods, colour, marker, letters,
                   cost_key="cost_fine_J", cost_label="mean J_fine of flown track"):
    from matplotlib.ticker import PercentFormatter
    groups = defaultdict(list)           # (method, level) -> rows
    for r, v in zip(rows, param.values):
        if v is not None:
            groups[(r["method"], v)].append(r)

    def rate_of(g):
        return wilson(sum(1 for r in g if r["success"] == 1.0), len(g))

    def cost_of(g):
        xs = [r[cost_key] for r in g if r["success"] == 1.0 and r[cost_key] is not None]
        return mean_ci(xs) if xs else None

    panel_title(ax_rate, letters[0], "success rate vs %s" % param.key)
    panel_title(ax_cost, letters[1], "cost of successful runs vs %s" % param.key)
    for ax in (ax_rate, ax_cost):
        style_axes(ax)
        ax.set_xlabel(param.label())
    ax_rate.set_ylabel("runs hitting all targets")
    ax_rate.yaxis.set_major_formatter(PercentFormatter(1.0, decimals=0))
    ax_rate.set_ylim(0, 1.08)
    ax_cost.set_ylabel(cost_label)

    if param.is_method or not param.numeric:
        # Bars: one group per level, one bar per method (one bar per level if it is the method).
        series = [None] if param.is_method else methods
        nb = len(series)
        width = 0.55 if param.is_method else 0.8 / nb
        for si, m in enumerate(series):
            for li, level in enumerate(param.levels):
                mm = level if param.is_method else m
                g = groups.get((mm, level))
                if not g:
                    continue
                x = li + (si - (nb - 1) / 2) * width
                c = colour[mm]
                p, lo, hi = rate_of(g)
                ax_rate.bar(x, p, width * 0.92, color=c, alpha=0.85,
                            yerr=[[p - lo], [hi - p]], ecolor="#333333", capsize=2,
                            error_kw={"linewidth": 0.8},
                            label=m if (m is not None and li == 0) else None)
                if nb <= 4:
                    ax_rate.text(x, min(hi, 1.0) + 0.015, "n=%d" % len(g), ha="center",
                                 va="bottom", fontsize=6.5, color="#444444")
                cm = cost_of(g)
                if cm is not None:
                    ax_cost.bar(x, cm[0], width * 0.92, color=c, alpha=0.85, yerr=cm[1],
                                ecolor="#333333", capsize=2, error_kw={"linewidth": 0.8},
                                label=m if (m is not None and li == 0) else None)
        labels = [fmt_level(v) for v in param.levels]
        rot = 30 if (len(labels) > 6 or max([len(s) for s in labels] + [0]) > 10) else 0
        for ax in (ax_rate, ax_cost):
            ax.set_xticks(range(len(labels)))
            ax.set_xticklabels(labels, rotation=rot, ha="right" if rot else "center")
            ax.set_xlim(-0.6, len(labels) - 0.4)
            ax.grid(False, axis="x")
    else:
        # Lines; each method's points shifted a little sideways so that error bars stay apart.
        span = (param.levels[-1] - param.levels[0]) if len(param.levels) > 1 else 1.0
        dodge = 0.012 * span
        for mi, m in enumerate(methods):
            off = (mi - (len(methods) - 1) / 2) * dodge
            xs, ps, errs, cx, cy, ce = [], [], [[], []], [], [], []
            for level in param.levels:
                g = groups.get((m, level))
                if not g:
                    continue
                p, lo, hi = rate_of(g)
                xs.append(level + off)
                ps.append(p)
                errs[0].append(p - lo)
                errs[1].append(hi - p)
                cm = cost_of(g)
                if cm is not None:
                    cx.append(level + off)
                    cy.append(cm[0])
                    ce.append(cm[1])
            if not xs:
                continue
            c, mk = colour[m], marker[m]
            ax_rate.errorbar(xs, ps, yerr=errs, color=c, marker=mk, markersize=4.5,
                             linewidth=1.4, capsize=2, elinewidth=0.7, label=m)
            if cx:
                ax_cost.errorbar(cx, cy, yerr=ce, color=c, marker=mk, markersize=4.5,
                                 linewidth=1.4, capsize=2, elinewidth=0.7, label=m)
        for ax in (ax_rate, ax_cost):
            set_level_ticks(ax, param.levels)
        if len(param.levels) == 1:
            x = param.levels[0]
            pad = abs(x) * 0.5 if x else 1.0
            ax_rate.set_xlim(x - pad, x + pad)
        ax_cost.set_xlim(ax_rate.get_xlim())     # the same values at the same places
    if not any(r["success"] == 1.0 for r in rows):
        ax_cost.text(0.5, 0.5, "no successful run", transform=ax_cost.transAxes, ha="center",
                     va="center", color="#888888")


def draw_tradeoff(ax, rows, methods, colour, marker, letter):
    panel_title(ax, letter, "k trade-off: fuel vs threat (successful runs)")
    style_axes(ax)
    ax.set_xlabel("mean flown length (km)")
    ax.set_ylabel("mean threat cost of flown track")
    curves = []
    all_y = []
    for mi, m in enumerate(methods):
        by_k = defaultdict(list)
        for r in rows:
            if (r["method"] == m and r["success"] == 1.0 and r["k"] is not None
                    and r["length_km"] is not None and r["threat_cost"] is not None):
                by_k[round(r["k"], 9)].append(r)
        ks = sorted(by_k)
        if not ks:
            continue
        xs = [statistics.fmean(r["length_km"] for r in by_k[k]) for k in ks]
        ys = [statistics.fmean(r["threat_cost"] for r in by_k[k]) for k in ks]
        n = sum(len(by_k[k]) for k in ks)
        curves.append((mi, m, ks, xs, ys, n))
        all_y += ys
    if not curves:
        ax.text(0.5, 0.5, "no successful run", transform=ax.transAxes, ha="center",
                va="center", color="#888888")
        return None, []
    pos = [y for y in all_y if y > 0]
    if pos and len(pos) == len(all_y) and max(pos) / min(pos) > 100:
        ax.set_yscale("log")
        ax.set_ylabel("mean threat cost of flown track (log)")
    for mi, m, ks, xs, ys, n in curves:
        c, mk = colour[m], marker[m]
        ax.plot(xs, ys, color=c, marker=mk, markersize=4.5, linewidth=1.4,
                label="%s (%d successful runs, %d value%s of k)" % (
                    m, n, len(ks), "" if len(ks) == 1 else "s"))
    ax.margins(x=0.12, y=0.1)

    legend = ax.legend(fontsize=8, frameon=False, loc="best",
                       title="each point: mean over the successful runs at one k",
                       title_fontsize=7.5)
    return legend, curves


def label_k(ax, curves, legend, colour):
    """k labels on the trade-off curves: the ends of every curve, the middle too with at most
    two curves, every point of a short curve. Called once the figure is laid out: each label
    goes to the first of eight places around its point that covers no marker, no other label
    and not the legend (the least covered one when none is free); a label of the same k as one
    already placed a few pixels away is left out."""
    fontsize = 7.5
    px_per_pt = ax.figure.dpi / 72.0
    frame = ax.get_window_extent()
    obstacles = []                      # (x0, y0, x1, y1) in display pixels
    anchors = []
    for mi, m, ks, xs, ys, n in curves:
        pts = ax.transData.transform(list(zip(xs, ys)))
        for (px, py) in pts:
            obstacles.append((px - 4, py - 4, px + 4, py + 4))
        for (ax0, ay0), (ax1, ay1) in zip(pts, pts[1:]):
            for t in (0.2, 0.4, 0.6, 0.8):
                qx, qy = ax0 + t * (ax1 - ax0), ay0 + t * (ay1 - ay0)
                obstacles.append((qx - 1.5, qy - 1.5, qx + 1.5, qy + 1.5))
        at = {0, len(ks) - 1}
        if len(ks) >= 5 and len(curves) <= 2:
            at.add(len(ks) // 2)
        if len(ks) <= 4:
            at = set(range(len(ks)))
        for i in sorted(at):
            end = i in (0, len(ks) - 1)
            anchors.append((0 if end else 1, len(anchors), m, "k=%s" % kfmt(ks[i]), pts[i]))
    if legend is not None:
        b = legend.get_window_extent()
        obstacles.append((b.x0, b.y0, b.x1, b.y1))
    anchors.sort(key=lambda a: a[:2])  # the ends of every curve first, then the middles

    def overlap(a, b):
        w = min(a[2], b[2]) - max(a[0], b[0])
        h = min(a[3], b[3]) - max(a[1], b[1])
        return w * h if w > 0 and h > 0 else 0.0

    places = [(6, 3), (-6, 3), (6, -3), (-6, -3), (0, 7), (0, -7), (9, 0), (-9, 0)]
    placed = []                         # (text, anchor x, anchor y)
    for _, _, m, text, (px, py) in anchors:
        if any(t == text and abs(qx - px) < 14 and abs(qy - py) < 14 for t, qx, qy in placed):
            continue
        w = len(text) * 0.6 * fontsize * px_per_pt
        h = 1.15 * fontsize * px_per_pt
        best = None
        for dx, dy in places:
            ox, oy = px + dx * px_per_pt, py + dy * px_per_pt
            x0 = ox if dx > 0 else (ox - w if dx < 0 else ox - w / 2)
            y0 = oy if dy > 0 else (oy - h if dy < 0 else oy - h / 2)
            box = (x0, y0, x0 + w, y0 + h)
            cost = sum(overlap(box, o) for o in obstacles)
            outside = (max(0, frame.x0 - box[0]) + max(0, box[2] - frame.x1)
                       + max(0, frame.y0 - box[1]) + max(0, box[3] - frame.y1))
            cost += outside * h * 4
            if best is None or cost < best[0] - 1e-9:
                best = (cost, dx, dy, box)
            if cost == 0:
                break
        cost, dx, dy, box = best
        obstacles.append(box)
        placed.append((text, px, py))
        ax.annotate(text, ax.transData.inverted().transform((px, py)),
                    textcoords="offset points", xytext=(dx, dy), fontsize=fontsize,
                    color=colour[m], ha="left" if dx > 0 else ("right" if dx < 0 else "center"),
                    va="bottom" if dy > 0 else ("top" if dy < 0 else "center"))


def draw_planning(ax, rows, methods, colour, marker, letter):
    panel_title(ax, letter, "planning time vs threat count (all runs)")
    style_axes(ax)
    ax.set_xlabel("threats per scenario (radars + SAM sites)")
    ax.set_ylabel("planning time per run (ms)")
    pts = [(r["method"], r["threats"], r["planning_ms"]) for r in rows
           if r["threats"] is not None and r["planning_ms"] is not None]
    if not pts:
        ax.text(0.5, 0.5, "no planning time", transform=ax.transAxes, ha="center",
                va="center", color="#888888")
        return
    times = [t for _, _, t in pts]
    pos = [t for t in times if t > 0]
    log = bool(pos) and max(pos) / min(pos) > 100
    hidden = 0
    if log:
        ax.set_yscale("log")
        hidden = len(times) - len(pos)
    counts = sorted(set(x for _, x, _ in pts))
    gaps = [b - a for a, b in zip(counts, counts[1:])]
    step = min(gaps) if gaps else 1.0
    nm = len(methods)
    dodge = 0.5 * step / max(nm, 1)    # methods side by side around each threat count
    for mi, m in enumerate(methods):
        mine = [(x, t) for mm, x, t in pts if mm == m and (t > 0 or not log)]
        if not mine:
            continue
        off = (mi - (nm - 1) / 2) * dodge
        c = colour[m]
        ax.scatter([x + off for x, _ in mine], [t for _, t in mine], s=7, color=c, alpha=0.3,
                   linewidths=0, marker=marker[m], rasterized=False)
        by_x = defaultdict(list)
        for x, t in mine:
            by_x[x].append(t)
        xs = sorted(by_x)
        ax.plot([x + off for x in xs], [statistics.median(by_x[x]) for x in xs], color=c,
                marker=marker[m], markersize=4.5, linewidth=1.6,
                label="%s: median of %d runs" % (m, len(mine)))
    set_level_ticks(ax, counts)
    if len(counts) == 1:
        x = counts[0]
        ax.set_xlim(x - max(1.0, 0.5 * abs(x)), x + max(1.0, 0.5 * abs(x)))
    title = "dots: single runs"
    if hidden:
        title += "; %d at 0 ms not shown" % hidden
    return ax.legend(fontsize=8, frameon=False, loc="best", title=title, title_fontsize=7.5)


# ---------------------------------------------------------------------------------------------
# Team runs
# ---------------------------------------------------------------------------------------------
class Team:
    """The team runs of a campaign (a `uavs` value), each in its series: the values of the
    varied team keys (TEAM_SERIES_KEYS), and the method when the team runs have several."""

    def __init__(self, rows, param_columns, methods):
        self.rows = [r for r in rows if r.get("uavs") is not None]
        self.sizes = sorted(set(int(r["uavs"]) for r in self.rows))
        keys = ["param:" + k for k in TEAM_SERIES_KEYS]
        keys = [c for c in keys if c in param_columns and any(r[c] for r in self.rows)]
        by_method = len(set(r["method"] for r in self.rows)) > 1
        names = (["method"] if by_method else []) + [c[len("param:"):] for c in keys]
        self.title = ", ".join(names)
        # Each team row's series; the series in the methods' order, then each key's values in
        # the order of their first appearance (the campaign's order).
        firsts = {}
        for r in self.rows:
            for c in keys:
                firsts.setdefault((c, r[c]), len(firsts))
        parts = [([r["method"]] if by_method else []) + [r[c] for c in keys] for r in self.rows]
        rank = {}
        for r, p in zip(self.rows, parts):
            rank.setdefault(tuple(p), ((methods.index(r["method"]),) if by_method else ())
                            + tuple(firsts[(c, r[c])] for c in keys))
        self.series = [", ".join(v or "-" for v in p) or "all team runs" for p in parts]
        self.labels = [", ".join(v or "-" for v in p) or "all team runs"
                       for p in sorted(rank, key=rank.get)]
        # The separation wanted: a column of its own, else a varied team.min_separation_km.
        self.wanted = []
        for column in ("min_separation_wanted_km", "param:team.min_separation_km"):
            values = []
            for r in self.rows:
                v = r.get(column)
                if isinstance(v, str):
                    try:
                        v = to_number(v)
                    except ValueError:
                        v = None
                if v is not None and v > 0:         # 0: no separation kept
                    values.append(v)
            if values:
                self.wanted = sorted(set(values))
                break

    def groups(self, label, size):
        return [r for r, s in zip(self.rows, self.series) if s == label and int(r["uavs"]) == size]


def team_series_points(ax, team, colour, marker, pick, successful_only):
    """One errorbar series per team series: the mean of pick(row) at each team size, bars
    from the least to the largest value. Returns the number of points drawn."""
    step = min([b - a for a, b in zip(team.sizes, team.sizes[1:])] or [1])
    ns = len(team.labels)
    points = 0
    for si, label in enumerate(team.labels):
        off = (si - (ns - 1) / 2) * 0.09 * step
        xs, ys, lo, hi = [], [], [], []
        for n in team.sizes:
            vals = [pick(r) for r in team.groups(label, n)
                    if (r["success"] == 1.0 or not successful_only) and pick(r) is not None]
            if not vals:
                continue
            m = statistics.fmean(vals)
            xs.append(n + off)
            ys.append(m)
            lo.append(m - min(vals))
            hi.append(max(vals) - m)
        if not xs:
            continue
        ax.errorbar(xs, ys, yerr=[lo, hi], color=colour[label], marker=marker[label],
                    markersize=4.5, linewidth=1.4, capsize=2.5, elinewidth=0.8, label=label)
        points += len(xs)
    return points


def team_size_axis(ax, team):
    style_axes(ax)
    ax.set_xlabel("UAVs in the team")
    set_level_ticks(ax, [float(n) for n in team.sizes])
    lo, hi = team.sizes[0], team.sizes[-1]
    pad = 0.5 if hi > lo else 1.0
    ax.set_xlim(lo - pad, hi + pad)


def draw_team(ax_key, axes, team, colour, marker, letters):
    """The section by team size: a key of the series, then success rate, makespan, team J and
    least separation against the number of UAVs. Returns ([(letter, title, points)], the
    legends that need room)."""
    from matplotlib.lines import Line2D
    from matplotlib.ticker import PercentFormatter
    from matplotlib.transforms import blended_transform_factory
    ax_key.axis("off")
    handles = [Line2D([], [], color=colour[s], marker=marker[s], markersize=5, linewidth=1.6)
               for s in team.labels]
    title = "by team size (%s-%s): " % (letters[0], letters[3])
    title += ("one series per %s; " % team.title) if team.title else ""
    title += ("markers: means over the runs; bars: least to largest value (in (%s): "
              "Wilson's 95 %% interval)" % letters[0])
    ax_key.legend(handles, team.labels, loc="center", ncol=min(len(team.labels), 6),
                  frameon=False, fontsize=9.5, title=title, title_fontsize=9,
                  handlelength=2.2, columnspacing=2.0)
    ax_rate, ax_span, ax_cost, ax_sep = axes
    panels, legends = [], []

    # Success rate, Wilson's interval.
    text = "success rate vs team size"
    panel_title(ax_rate, letters[0], text)
    team_size_axis(ax_rate, team)
    ax_rate.set_ylabel("runs hitting all targets")
    ax_rate.yaxis.set_major_formatter(PercentFormatter(1.0, decimals=0))
    ax_rate.set_ylim(0, 1.08)
    step = min([b - a for a, b in zip(team.sizes, team.sizes[1:])] or [1])
    ns = len(team.labels)
    points = 0
    for si, label in enumerate(team.labels):
        off = (si - (ns - 1) / 2) * 0.09 * step
        xs, ps, errs = [], [], [[], []]
        for n in team.sizes:
            g = team.groups(label, n)
            if not g:
                continue
            p, lo, hi = wilson(sum(1 for r in g if r["success"] == 1.0), len(g))
            xs.append(n + off)
            ps.append(p)
            errs[0].append(p - lo)
            errs[1].append(hi - p)
        if xs:
            ax_rate.errorbar(xs, ps, yerr=errs, color=colour[label], marker=marker[label],
                             markersize=4.5, linewidth=1.4, capsize=2.5, elinewidth=0.8)
            points += len(xs)
    panels.append((letters[0], text, points))

    # Makespan of the successful runs, in hours when long.
    spans = [r["makespan_s"] for r in team.rows if r.get("makespan_s") is not None]
    hours = bool(spans) and max(spans) > 7200
    text = "makespan vs team size (successful runs)"
    panel_title(ax_span, letters[1], text)
    team_size_axis(ax_span, team)
    ax_span.set_ylabel("makespan, last target hit (%s)" % ("h" if hours else "s"))
    points = team_series_points(
        ax_span, team, colour, marker,
        lambda r: None if r.get("makespan_s") is None else
        (r["makespan_s"] / 3600.0 if hours else r["makespan_s"]), True)
    if not points:
        ax_span.text(0.5, 0.5, "no successful run", transform=ax_span.transAxes, ha="center",
                     va="center", color="#888888")
    panels.append((letters[1], text, points))

    # Team total J of the successful runs.
    text = "team cost vs team size (successful runs)"
    panel_title(ax_cost, letters[2], text)
    team_size_axis(ax_cost, team)
    ax_cost.set_ylabel("team total J (sum over the UAVs)")
    points = team_series_points(ax_cost, team, colour, marker,
                                lambda r: r.get("team_total_J"), True)
    if not points:
        ax_cost.text(0.5, 0.5, "no successful run", transform=ax_cost.transAxes, ha="center",
                     va="center", color="#888888")
    panels.append((letters[2], text, points))

    # Least separation of every run, against the separation wanted when known.
    text = "least separation vs team size (all runs)"
    panel_title(ax_sep, letters[3], text)
    team_size_axis(ax_sep, team)
    seps = [r["min_separation_km"] for r in team.rows if r.get("min_separation_km") is not None]
    ylabel = "least distance between two UAVs (km)"
    values = [v for v in seps + team.wanted]
    if values and min(values) > 0 and max(values) / min(values) > 30:
        ax_sep.set_yscale("log")
        ylabel = "least distance between two UAVs (km, log)"
    ax_sep.set_ylabel(ylabel)
    points = team_series_points(ax_sep, team, colour, marker,
                                lambda r: r.get("min_separation_km"), False)
    for w in team.wanted:
        ax_sep.axhline(w, color="#555555", linestyle="--", linewidth=1.0,
                       label="separation wanted: %g km" % w)
    on_x = blended_transform_factory(ax_sep.transData, ax_sep.transAxes)
    for n in team.sizes:
        if not any(r.get("min_separation_km") is not None for r in team.rows
                   if int(r["uavs"]) == n):
            ax_sep.text(n, 0.5, "no pair" if n == 1 else "not measured", transform=on_x,
                        ha="center", va="center", fontsize=7.5, color="#888888")
    if team.wanted:
        lines = [ln for ln in ax_sep.get_lines() if ln.get_label().startswith("separation")]
        legends.append((ax_sep, ax_sep.legend(handles=lines, fontsize=8, frameon=False,
                                              loc="best")))
    panels.append((letters[3], text, points))
    return panels, legends



def make_room(ax, legend):
    """Raise the top of the y axis so that the legend has a band of its own above the data."""
    box, frame = legend.get_window_extent(), ax.get_window_extent()
    share = box.height / frame.height + 0.03
    if share > 0.6:
        return
    y0, y1 = ax.get_ylim()
    if ax.get_yscale() == "log":
        top = 10 ** (math.log10(y0) + (math.log10(y1) - math.log10(y0)) / (1 - share))
    else:
        top = y0 + (y1 - y0) / (1 - share)
    ax.set_ylim(y0, top)


def draw(rows, params, methods, out_path, team=None):
    """Draws report.png; returns the team panels drawn as (letter, title, points)."""
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcdefaults()      # not the user's matplotlibrc: same CSV, same PNG
    import matplotlib.pyplot as plt
    plt.rcParams.update({
        "svg.hashsalt": "uavsim-campaign-report",
        "font.family": "DejaVu Sans",
        "font.size": 9,
        "axes.titlesize": 10.5,
        "axes.labelsize": 9,
        "xtick.labelsize": 8,
        "ytick.labelsize": 8,
        "axes.linewidth": 0.8,
        "savefig.dpi": 150,
    })
    colour = {m: PALETTE[i % len(PALETTE)] for i, m in enumerate(methods)}
    marker = {m: MARKERS[i % len(MARKERS)] for i, m in enumerate(methods)}
    from matplotlib.lines import Line2D
    letters = "abcdefghijklmnopqrstuvwxyz"
    team_panels = []
    if team is None:
        nrows = len(params) + 1
        fig = plt.figure(figsize=(11, 3.5 * nrows + 1.0), constrained_layout=True, dpi=150)
        grid = fig.add_gridspec(nrows + 1, 2, height_ratios=[0.1] + [1.0] * nrows)
    else:
        # The team section takes the place of the uavs parameter's row (its values are whole
        # teams), else comes after the parameters' rows; the last row only for one-UAV runs.
        shown = [p for p in params if p.key != "uavs"]
        at = next((i for i, p in enumerate(params) if p.key == "uavs"), len(params))
        sections = [("param", p) for p in shown]
        sections.insert(sum(1 for p in params[:at] if p.key != "uavs"), ("team", None))
        solo = [r for r in rows if r.get("uavs") is None]
        if solo:
            sections.append(("last", None))
        ratios = [0.1]
        for kind, _ in sections:
            ratios += [0.1, 1.0, 1.0] if kind == "team" else [1.0]
        panel_rows = sum(2 if kind == "team" else 1 for kind, _ in sections)
        fig = plt.figure(figsize=(11, 3.5 * panel_rows + 1.35), constrained_layout=True,
                         dpi=150)
        grid = fig.add_gridspec(len(ratios), 2, height_ratios=ratios)
    # One legend of the methods' colours and markers for every panel, under the title.
    key = fig.add_subplot(grid[0, :])
    key.axis("off")
    key.legend([Line2D([], [], color=colour[m], marker=marker[m], markersize=5, linewidth=1.6)
                for m in methods], methods, loc="center", ncol=min(len(methods), 8),
               frameon=False, fontsize=9.5, title="planning method", title_fontsize=9,
               handlelength=2.2, columnspacing=2.0)
    if team is None:
        axes = [[fig.add_subplot(grid[i + 1, j]) for j in range(2)] for i in range(nrows)]
        li = 0
        for i, p in enumerate(params):
            draw_param_row(axes[i][0], axes[i][1], p, rows, methods, colour, marker,
                           letters[li:li + 2])
            li += 2
        trade_ax = axes[-1][0]
        trade_legend, curves = draw_tradeoff(axes[-1][0], rows, methods, colour, marker,
                                             letters[li])
        legends = [(axes[-1][0], trade_legend),
                   (axes[-1][1], draw_planning(axes[-1][1], rows, methods, colour, marker,
                                               letters[li + 1]))]
    else:
        def cost_of(p):
            """A team's summary has no flown track of its own: the cost of a parameter's
            runs is the team's total J when none of its successful runs has a J_fine."""
            if any(r["success"] == 1.0 and r["cost_fine_J"] is not None and v is not None
                   for r, v in zip(rows, p.values)):
                return "cost_fine_J", "mean J_fine of flown track"
            return "team_total_J", "mean team total J"
        # The team's series in colours and markers after the methods', so that neither is
        # taken for the other.
        offset = len(methods)
        t_colour = {s: PALETTE[(offset + i) % len(PALETTE)] for i, s in enumerate(team.labels)}
        t_marker = {s: MARKERS[(offset + i) % len(MARKERS)] for i, s in enumerate(team.labels)}
        gi, li = 1, 0
        legends, curves, trade_ax, trade_legend = [], [], None, None
        for kind, p in sections:
            if kind == "param":
                a, b = fig.add_subplot(grid[gi, 0]), fig.add_subplot(grid[gi, 1])
                gi += 1
                draw_param_row(a, b, p, rows, methods, colour, marker, letters[li:li + 2],
                               *cost_of(p))
                li += 2
            elif kind == "team":
                t_key = fig.add_subplot(grid[gi, :])
                t_axes = [fig.add_subplot(grid[gi + 1 + i // 2, i % 2]) for i in range(4)]
                gi += 3
                team_panels, t_legends = draw_team(t_key, t_axes, team, t_colour, t_marker,
                                                   letters[li:li + 4])
                legends += t_legends
                li += 4
            else:
                a, b = fig.add_subplot(grid[gi, 0]), fig.add_subplot(grid[gi, 1])
                gi += 1
                trade_ax = a
                trade_legend, curves = draw_tradeoff(a, solo, methods, colour, marker,
                                                     letters[li])
                legends += [(a, trade_legend),
                            (b, draw_planning(b, solo, methods, colour, marker,
                                              letters[li + 1]))]
                li += 2

    n_ok = sum(1 for r in rows if r["success"] == 1.0)
    scenarios = len(set(r["scenario"] for r in rows))
    title = "Campaign report: %d runs (%d successful), %d method%s, %d scenario%s" % (
        len(rows), n_ok, len(methods), "" if len(methods) == 1 else "s", scenarios,
        "" if scenarios == 1 else "s")
    if team is not None:
        lo, hi = team.sizes[0], team.sizes[-1]
        title += ", teams of %s UAV%s" % (
            "%d" % lo if lo == hi else "%d to %d" % (lo, hi), "" if hi == 1 else "s")
    fig.suptitle(title, fontsize=12.5, fontweight="bold")
    note = ("Success: all targets hit. Costs and the trade-off use successful runs only. "
            "Error bars: 95 % intervals (Wilson for rates, \u00b11.96 s.e. for means).")
    if team is not None:
        note = ("Success: all targets hit. Costs and makespans use successful runs only; "
                "separations all runs. Error bars: 95 % intervals (Wilson for rates, "
                "\u00b11.96 s.e. for means),\nbut in the panels by team size: least to "
                "largest value over the runs (Wilson's interval for the success rate).")
        if not solo:
            note += (" No k trade-off or planning time: a team's summary records neither "
                     "(docs/teams.md).")
    if not params:
        note = "No varied parameter (no param: column). " + note
    fig.supxlabel(note, fontsize=7.5, color="#555555")
    if hasattr(fig, "get_layout_engine"):
        fig.get_layout_engine().set(h_pad=0.08, hspace=0.04)

    fig.canvas.draw()            # lays the figure out, so that legends have a size
    for ax, legend in legends:
        if legend is not None:
            make_room(ax, legend)
    if curves:
        fig.canvas.draw()        # the new limits, then the labels around the points
        label_k(trade_ax, curves, trade_legend, colour)

    folder = os.path.dirname(os.path.abspath(out_path))
    fd, tmp = tempfile.mkstemp(prefix=".report-", suffix=".png.tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=150, metadata={"Software": None})
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, out_path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        plt.close(fig)
    return team_panels


def ensure_matplotlib():
    """Hand over to Debian's python3 when this interpreter has no matplotlib."""
    if importlib.util.find_spec("matplotlib") is not None:
        return
    debian = "/usr/bin/python3"
    if (os.environ.get("CAMPAIGN_REPORT_REEXEC") != "1" and os.path.exists(debian)
            and os.path.realpath(sys.executable) != os.path.realpath(debian)):
        os.environ["CAMPAIGN_REPORT_REEXEC"] = "1"
        os.execv(debian, [debian, os.path.abspath(__file__)] + sys.argv[1:])
    print("%s: error: matplotlib is missing (apt-get install python3-matplotlib and run "
          "with /usr/bin/python3)" % PROG, file=sys.stderr)
    sys.exit(1)


def main(argv):
    if len(argv) != 2 or argv[0] in ("-h", "--help"):
        print("usage: campaign_report.py RESULTS.csv REPORT.png", file=sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    csv_path, out_path = argv
    try:
        rows, param_columns = read_results(csv_path)
    except DataError as e:
        print("%s: error: %s: %s" % (PROG, csv_path, e), file=sys.stderr)
        return 2
    out_dir = os.path.dirname(os.path.abspath(out_path))
    if not os.path.isdir(out_dir):
        print("%s: error: %s: no such folder for the figure" % (PROG, out_path),
              file=sys.stderr)
        return 2
    ensure_matplotlib()
    methods = ordered_methods(rows)
    params = [Param(c, rows, methods) for c in param_columns]
    team = (Team(rows, param_columns, methods) if any(r.get("uavs") is not None for r in rows)
            else None)
    try:
        team_panels = draw(rows, params, methods, out_path, team)
    except OSError as e:
        print("%s: error: %s: cannot write the figure: %s" % (PROG, out_path, e),
              file=sys.stderr)
        return 1
    print("wrote %s (%d runs, %d methods)" % (out_path, len(rows), len(methods)))
    if team is not None:
        lo, hi = team.sizes[0], team.sizes[-1]
        print("team panels by team size (%d team runs, %s UAV%s, %d series): %s" % (
            len(team.rows), "%d" % lo if lo == hi else "%d to %d" % (lo, hi),
            "" if hi == 1 else "s", len(team.labels),
            "; ".join("(%s) %s: %d points" % p for p in team_panels)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
