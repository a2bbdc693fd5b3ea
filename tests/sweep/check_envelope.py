#!/usr/bin/env python3
"""Checks an envelope plot of scripts/sweep_envelope.py against the table it was drawn from: at
every point of the sweep the picture shows the colour of that point's class, and the class is the
one the table gives (green where every run at the point passed, else its most frequent failure).

    check_envelope.py results.csv envelope.png X Y
Exits 0 when they agree, 1 with the disagreements listed.
"""
import collections
import csv
import json
import sys

import matplotlib.colors
import matplotlib.image


def main():
    table, png, x, y = sys.argv[1:5]
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    expected = collections.defaultdict(list)
    for row in rows:
        expected[(float(row[x]), float(row[y]))].append(
            "pass" if row["passed"] == "1" else row["category"])
    drawn = json.load(open(png + ".json"))
    image = matplotlib.image.imread(png)
    problems = []
    if len(drawn["points"]) != len(expected):
        problems.append(f"{len(drawn['points'])} points drawn, the table has {len(expected)}")
    if drawn["colours"].get("pass") is None or any(
            c == drawn["colours"]["pass"] for k, c in drawn["colours"].items() if k != "pass"):
        problems.append("the success colour is missing or shared with a failure")
    for p in drawn["points"]:
        outcomes = expected.get((p["x"], p["y"]))
        if outcomes is None:
            problems.append(f"point ({p['x']}, {p['y']}) is not in the table")
            continue
        failures = [c for c in outcomes if c != "pass"]
        want = "pass" if not failures else collections.Counter(failures).most_common(1)[0][0]
        if p["class"] != want:
            problems.append(f"({p['x']}, {p['y']}): drawn as {p['class']}, the table says {want}")
        pixel = image[int(round(p["py"])), int(round(p["px"]))][:3]
        colour = matplotlib.colors.to_rgb(drawn["colours"][want])
        if max(abs(a - b) for a, b in zip(pixel, colour)) > 2.5 / 255:
            problems.append(f"({p['x']}, {p['y']}): pixel {tuple(pixel)} is not {want}'s {colour}")
    successes = sum(1 for p in drawn["points"] if p["class"] == "pass")
    print(f"check_envelope: {len(drawn['points'])} points, {successes} in the success region")
    for problem in problems:
        print("check_envelope:", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
