#!/usr/bin/env python3
"""Draws an exported run (uavsim export --format geojson) over longitude/latitude axes.

    python3 scripts/geojson_plot.py RUN.geojson OUT.png

A check that the export lands where the run flew: the picture should match the run's
figure.png (docs/export.md), with degrees on the axes instead of km. Needs matplotlib
(Debian's python3-matplotlib); a python3 without it hands over to /usr/bin/python3.
"""
import json
import math
import os
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    try:
        import matplotlib
    except ImportError:
        if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
            os.execv("/usr/bin/python3", ["/usr/bin/python3"] + argv)
        print("geojson_plot: needs matplotlib (apt-get install python3-matplotlib)", file=sys.stderr)
        return 1
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    with open(argv[1]) as f:
        doc = json.load(f)
    feats = doc["features"]
    fig, ax = plt.subplots(figsize=(9, 8))
    seen = set()

    def label(name):
        if name in seen:
            return None
        seen.add(name)
        return name

    # Geodesic circles on the ground (docs/export.md): SAM ranges under the kill zones.
    for f in feats:
        p, g = f["properties"], f["geometry"]
        if p["kind"] == "sam_range":
            ring = g["coordinates"][0]
            ax.add_patch(Polygon(ring, closed=True, facecolor=(0.48, 0.23, 0.61, 0.08), edgecolor=(0.48, 0.23, 0.61),
                                 linewidth=0.6, linestyle="--", label=label("SAM range")))
    for f in feats:
        p, g = f["properties"], f["geometry"]
        if p["kind"] == "kill_zone":
            ring = g["coordinates"][0]
            ax.add_patch(Polygon(ring, closed=True, facecolor=(1, 0.3, 0.3, 0.25), edgecolor=(0.8, 0.2, 0.2),
                                 linewidth=0.8, label=label("Radar kill zone")))
    for f in feats:
        p, g = f["properties"], f["geometry"]
        if p["kind"] == "plan":
            xs, ys = zip(*g["coordinates"])
            initial = p.get("plan") == "initial"
            ax.plot(xs, ys, color="#00a000" if initial else "#e00000", linewidth=1.0,
                    label=label("Initial plan" if initial else "Replanned plan"))
    for f in feats:
        p, g = f["properties"], f["geometry"]
        if p["kind"] == "flown_track":
            xs, ys = zip(*g["coordinates"])
            ax.plot(xs, ys, color="#202020", linewidth=2.0, label=label("Flown track"))
    style = {"radar": ("^", "#1f3c88", "Radar"), "sam": ("s", "#7a3b9c", "SAM site"),
             "target": ("D", "#d00000", "Target"), "target_move": ("D", "none", "Target moved to"),
             "hit": ("*", "#ffcc00", "Hit")}
    for f in feats:
        p, g = f["properties"], f["geometry"]
        if p["kind"] in style and g["type"] == "Point":
            marker, colour, name = style[p["kind"]]
            x, y = g["coordinates"]
            ax.plot([x], [y], marker=marker, linestyle="none", markersize=12 if marker == "*" else 6,
                    markerfacecolor=colour, markeredgecolor="#d00000" if colour == "none" else "black",
                    label=label(name))
    # Degrees of longitude shrink with the cosine of latitude: equal ground distances look equal.
    lats = [c[1] for f in feats if f["geometry"]["type"] == "Point" for c in [f["geometry"]["coordinates"]]]
    ax.set_aspect(1.0 / math.cos(math.radians(sum(lats) / len(lats))))
    ax.set_xlabel("longitude (degrees east)")
    ax.set_ylabel("latitude (degrees north)")
    ax.set_title(f"{doc.get('name', '')}: the GeoJSON export on WGS84")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)  # off the map
    fig.tight_layout()
    tmp = argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110, metadata={"Software": None}, bbox_inches="tight")  # keeps the legend
    os.replace(tmp, argv[2])
    print(f"wrote {argv[2]} ({len(feats)} features)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
