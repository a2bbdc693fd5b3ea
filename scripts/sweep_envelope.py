#!/usr/bin/env python3
"""The mating envelope of a sweep: its runs in two chosen parameters, the success region in green
and each failure coloured by its reason (the `category` column of avalon-sweep's results.csv).

    scripts/sweep_envelope.py sweep-output/results.csv --x current.direction_deg \
        --y current.speed --out sweep-output/envelope.png

Where several runs share a point (a sweep of more than two parameters), the point is a success
only if all of them passed, and otherwise takes the colour of its most frequent failure.
Beside the PNG it writes FILE.json: each point's parameters, class and pixel position in the
image, and the colour of each class, so that a test can check the picture against the table.
"""
import argparse
import collections
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SUCCESS = "pass"
SUCCESS_COLOUR = "#2ca02c"
# Failure colours, in the order categories are first met in the table (never green).
FAILURE_COLOURS = ["#d62728", "#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                   "#bcbd22", "#17becf", "#000000"]


def read_points(path, x, y):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"sweep_envelope: {path}: no rows")
    for column in (x, y, "passed", "category"):
        if column not in rows[0]:
            sys.exit(f"sweep_envelope: {path}: no column '{column}'")
    points = collections.OrderedDict()
    for row in rows:
        key = (float(row[x]), float(row[y]))
        points.setdefault(key, []).append(SUCCESS if row["passed"] == "1" else row["category"])
    classes = {}
    for key, outcomes in points.items():
        failures = [c for c in outcomes if c != SUCCESS]
        classes[key] = (SUCCESS if not failures
                        else collections.Counter(failures).most_common(1)[0][0])
    return classes


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("csv", help="results.csv of avalon-sweep")
    parser.add_argument("--x", required=True, help="parameter (column) on the x axis")
    parser.add_argument("--y", required=True, help="parameter (column) on the y axis")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="", help="the sweep's name")
    args = parser.parse_args()

    classes = read_points(args.csv, args.x, args.y)
    colours = {SUCCESS: SUCCESS_COLOUR}
    for c in classes.values():
        if c not in colours:
            colours[c] = FAILURE_COLOURS[(len(colours) - 1) % len(FAILURE_COLOURS)]

    fig, ax = plt.subplots(figsize=(7.5, 5.5), dpi=100)
    xs = sorted({k[0] for k in classes})
    ys = sorted({k[1] for k in classes})
    # Square markers a little smaller than the grid's spacing (points are 1/72 in).
    for name, colour in colours.items():
        keys = [k for k, c in classes.items() if c == name]
        label = "passes" if name == SUCCESS else name
        ax.scatter([k[0] for k in keys], [k[1] for k in keys], marker="s", s=260, c=colour,
                   edgecolors="none", label=f"{label} ({len(keys)})")
    pad_x = (xs[-1] - xs[0]) * 0.08 or 1.0
    pad_y = (ys[-1] - ys[0]) * 0.08 or 1.0
    ax.set_xlim(xs[0] - pad_x, xs[-1] + pad_x)
    ax.set_ylim(ys[0] - pad_y, ys[-1] + pad_y)
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    ax.set_title(args.title or "mating envelope")
    ax.set_axisbelow(True)  # the grid behind the points, which sit on its lines
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    fig.tight_layout()
    # Under a temporary name, renamed when complete: the final name holds a whole PNG or nothing.
    folder, name = os.path.split(args.out)
    stem, ext = os.path.splitext(name)
    partial = os.path.join(folder, "." + stem + ".partial" + ext)
    try:
        fig.savefig(partial, format="png")
        os.replace(partial, args.out)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise

    # Where each point landed in the saved image (pixels from the top left).
    fig.canvas.draw()
    height = fig.get_size_inches()[1] * fig.dpi
    points = []
    for (x, y), c in classes.items():
        px, py = ax.transData.transform((x, y))
        points.append({"x": x, "y": y, "class": c, "px": float(px), "py": float(height - py)})
    partial = os.path.join(folder, "." + name + ".partial.json")
    with open(partial, "w") as f:
        json.dump({"x": args.x, "y": args.y, "colours": colours, "points": points}, f, indent=1)
    os.replace(partial, args.out + ".json")


if __name__ == "__main__":
    main()
