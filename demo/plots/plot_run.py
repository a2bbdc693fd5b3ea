#!/usr/bin/env python3
"""Plots of one Avalon run, from its telemetry CSV (matplotlib, Debian's python3-matplotlib).

    plot_run.py TELEMETRY.csv OUT_DIR [--summary SUMMARY.txt] [--title TEXT]

Writes three PNGs into OUT_DIR, every panel against time with the mating phases shaded:
  motion.png     depth, pitch, roll and speed through the water
  actuators.png  thruster and propulsor commands (fractions of full thrust), trim split
  mating.png     skirt pressure difference, leak rate and hold-down force

The columns are those ScenarioRunner writes (docs/docking.md), each named with its unit. The phases
come from the summary's event list when --summary is given (exact times: a phase shorter than the
telemetry interval, such as SEATED before the pump starts, still shows), else from the CSV's phase
column (to within one telemetry interval). Each PNG
carries two text chunks saying what it shows, read back by the tests: "avalon:panels" (the panel
titles, ";"-separated) and "avalon:phases" (JSON: [phase, start_s, end_s] for every shaded span).
Exit status 0 on success, 2 on a missing or malformed CSV or an unwritable output.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# One colour per mating phase (FREE is not shaded: it is the approach, the background).
PHASE_COLOURS = {
    "CONTACT": "#f4a261",
    "SEATED": "#e9c46a",
    "DEWATERING": "#2a9d8f",
    "SEALED": "#57cc99",
    "TRANSFER": "#8ecae6",
    "FLOODING": "#b5838d",
    "RELEASED": "#adb5bd",
}


class TelemetryError(Exception):
    pass


def read_telemetry(path):
    """Columns by name: floats, except phase and guidance (strings)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise TelemetryError(f"{path}: cannot read: {e.strerror}")
    if len(rows) < 2:
        raise TelemetryError(f"{path}: no telemetry rows (header only or empty)")
    header = rows[0]
    for required in ("time_s", "phase", "depth_m", "pitch_deg", "roll_deg", "skirt_dp_Pa"):
        if required not in header:
            raise TelemetryError(f"{path}:1: no column '{required}' (not an Avalon telemetry CSV?)")
    columns = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise TelemetryError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        for name, text in zip(header, row):
            if name in ("phase", "guidance"):
                columns[name].append(text)
                continue
            try:
                columns[name].append(float(text))
            except ValueError:
                raise TelemetryError(f"{path}:{line}: field '{name}' is not a number: '{text}'")
    return columns


def phase_spans(time, phase):
    """[phase, start, end] for each run of one phase; a span ends where the next one starts."""
    spans = []
    for t, p in zip(time, phase):
        if spans and spans[-1][0] == p:
            continue
        if spans:
            spans[-1][2] = t
        spans.append([p, t, t])
    if spans:
        spans[-1][2] = time[-1]
    return spans


def summary_spans(path, end_time):
    """[phase, start, end] from a summary's "events:" block (phase changes only, notes skipped)."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise TelemetryError(f"{path}: cannot read: {e.strerror}")
    if "events:\n" not in text:
        raise TelemetryError(f"{path}: no 'events:' block (not an Avalon summary?)")
    spans = [["FREE", 0.0, end_time]]
    event = re.compile(r"^\s+([\d.]+) s\s+(\w+)\s+->\s+(\w+)\b")
    for line in text.split("events:\n", 1)[1].splitlines():
        m = event.match(line)
        if not m or m.group(2) == m.group(3):
            continue
        t = float(m.group(1))
        spans[-1][2] = t
        spans.append([m.group(3), t, end_time])
    return spans


def shade_phases(axes, spans):
    for name, start, end in spans:
        colour = PHASE_COLOURS.get(name)
        if colour is None:
            continue
        for ax in axes:
            ax.axvspan(start, max(end, start + 1e-6), color=colour, alpha=0.35, lw=0,
                       label=name)


def phase_legend(fig, spans):
    seen = []
    handles = []
    for name, _, _ in spans:
        if name in PHASE_COLOURS and name not in seen:
            seen.append(name)
            handles.append(matplotlib.patches.Patch(color=PHASE_COLOURS[name], alpha=0.5,
                                                    label=name))
    if handles:
        fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize="small",
                   frameon=False, bbox_to_anchor=(0.5, 0.965))


def save(fig, path, panels, spans):
    # Written under a temporary name beside the final one and renamed when complete, as every
    # output of Avalon is (demo/output/safe_output.h): the final name holds a whole PNG or nothing.
    folder, name = os.path.split(path)
    stem, ext = os.path.splitext(name)
    partial = os.path.join(folder, "." + stem + ".partial" + ext)
    try:
        fig.savefig(partial, dpi=100, format="png", metadata={
            "avalon:panels": ";".join(panels),
            "avalon:phases": json.dumps([[n, s, e] for n, s, e in spans if n in PHASE_COLOURS]),
        })
        os.replace(partial, path)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    finally:
        plt.close(fig)
    print(path)


def figure(title, rows):
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(10, 2.1 * rows + 1.0))
    fig.suptitle(title, y=0.995)
    return fig, list(axes)


def plot_series(ax, t, values, title, unit, colour="#1d3557", label=None):
    ax.plot(t, values, color=colour, lw=1.4, label=label)
    ax.set_title(title, loc="left", fontsize="medium")
    ax.set_ylabel(unit)
    ax.grid(True, alpha=0.3)


def motion(c, spans, out_dir, title):
    t = c["time_s"]
    speed = [math.sqrt(u * u + v * v + w * w)
             for u, v, w in zip(c["u_r_m_s"], c["v_r_m_s"], c["w_r_m_s"])]
    panels = ["depth", "pitch", "roll", "speed through the water"]
    fig, axes = figure(title + ": motion", 4)
    shade_phases(axes, spans)
    plot_series(axes[0], t, c["depth_m"], panels[0], "m")
    axes[0].invert_yaxis()  # deeper is lower
    plot_series(axes[1], t, c["pitch_deg"], panels[1], "deg (bow up +)")
    plot_series(axes[2], t, c["roll_deg"], panels[2], "deg (stbd down +)")
    plot_series(axes[3], t, speed, panels[3], "m/s")
    axes[-1].set_xlabel("time [s]")
    phase_legend(fig, spans)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    save(fig, os.path.join(out_dir, "motion.png"), panels, spans)


def actuators(c, spans, out_dir, title):
    t = c["time_s"]
    thrusters = [n for n in c if n.startswith("f_") and "thruster" in n]
    propulsors = [n for n in c if n.startswith("f_") and n not in thrusters]
    trims = [n for n in c if n.startswith("trim_")]
    panels = ["thruster commands", "propulsor command", "trim"]
    fig, axes = figure(title + ": actuators", 3)
    shade_phases(axes, spans)
    colours = ["#1d3557", "#e63946", "#2a9d8f", "#6a4c93", "#f77f00"]
    for i, name in enumerate(thrusters):
        plot_series(axes[0], t, c[name], panels[0], "fraction of full thrust",
                    colours[i % len(colours)], name[2:].replace("_thruster", ""))
    for i, name in enumerate(propulsors):
        plot_series(axes[1], t, c[name], panels[1], "fraction of full thrust",
                    colours[i % len(colours)], name[2:])
    for i, name in enumerate(trims):
        plot_series(axes[2], t, c[name], panels[2], "fraction forward",
                    colours[i % len(colours)], name[5:])
    for ax, title in zip(axes, panels):
        ax.set_title(title, loc="left", fontsize="medium")  # also when a group is empty
        lines = ax.get_lines()
        if lines:
            ax.legend(handles=lines, fontsize="x-small", loc="upper right", ncol=4)
    axes[-1].set_xlabel("time [s]")
    phase_legend(fig, spans)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    save(fig, os.path.join(out_dir, "actuators.png"), panels, spans)


def mating(c, spans, out_dir, title):
    t = c["time_s"]
    panels = ["skirt pressure difference", "leak rate", "hold-down force"]
    fig, axes = figure(title + ": mating", 3)
    shade_phases(axes, spans)
    plot_series(axes[0], t, [v / 1000.0 for v in c["skirt_dp_Pa"]], panels[0], "kPa")
    plot_series(axes[1], t, [v * 1000.0 for v in c["leak_m3_s"]], panels[1], "L/s")
    plot_series(axes[2], t, [v / 1000.0 for v in c["hold_down_N"]], panels[2], "kN")
    axes[-1].set_xlabel("time [s]")
    phase_legend(fig, spans)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    save(fig, os.path.join(out_dir, "mating.png"), panels, spans)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("telemetry", help="telemetry CSV written by avalon-sim or avalon-demo")
    parser.add_argument("out_dir", help="where the PNGs go (created)")
    parser.add_argument("--summary", help="the run's summary.txt: exact phase times for the shading")
    parser.add_argument("--title", default="Avalon run", help="figure title prefix")
    args = parser.parse_args(argv)
    try:
        c = read_telemetry(args.telemetry)
        for required in ("u_r_m_s", "v_r_m_s", "w_r_m_s", "leak_m3_s", "hold_down_N"):
            if required not in c:
                raise TelemetryError(f"{args.telemetry}:1: no column '{required}'")
        os.makedirs(args.out_dir, exist_ok=True)
        if args.summary:
            spans = summary_spans(args.summary, c["time_s"][-1])
        else:
            spans = phase_spans(c["time_s"], c["phase"])
        motion(c, spans, args.out_dir, args.title)
        actuators(c, spans, args.out_dir, args.title)
        mating(c, spans, args.out_dir, args.title)
    except TelemetryError as e:
        print(f"plot_run.py: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"plot_run.py: cannot write into {args.out_dir}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
