#!/usr/bin/env python3
"""Tests of the plots of a run: avalon-sim --plots on a docking scenario writes three non-empty
PNGs with the expected panels, and the mating phases they shade start where the summary says
each phase was first reached (exactly from the summary's events; to within one telemetry
interval, the CSV's resolution, from the CSV alone).

    plot_run_test.py AVALON_SIM SCENARIO WORK_DIR
"""

import json
import os
import re
import subprocess
import sys
import unittest

from PIL import Image

AVALON_SIM, SCENARIO, WORK = sys.argv[1:4]
SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_run.py")
TELEMETRY_INTERVAL = 0.1  # [s], the scenario's telemetry_interval

EXPECTED_PANELS = {
    "motion.png": ["depth", "pitch", "roll", "speed through the water"],
    "actuators.png": ["thruster commands", "propulsor command", "trim"],
    "mating.png": ["skirt pressure difference", "leak rate", "hold-down force"],
}


def summary_phase_times(text):
    """{phase: first time [s]} from the summary's "phase times:" block (phases reached only)."""
    times = {}
    block = text.split("phase times:\n", 1)[1]
    for line in block.splitlines():
        m = re.match(r"^  (\w+)\s+(-|[\d.]+ s)$", line)
        if not m:
            break
        if m.group(2) != "-":
            times[m.group(1)] = float(m.group(2)[:-2])
    return times


class PlotsOfARun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(WORK, "plots")
        os.makedirs(cls.out, exist_ok=True)
        for name in EXPECTED_PANELS:
            if os.path.exists(os.path.join(cls.out, name)):
                os.remove(os.path.join(cls.out, name))
        summary = os.path.join(WORK, "summary.txt")
        run = subprocess.run([AVALON_SIM, SCENARIO, "--plots", cls.out, "--summary", summary,
                              "--quiet"], capture_output=True, text=True)
        cls.run_result = run
        with open(summary) as f:
            cls.summary = f.read()

    def test_run_succeeds_and_reports_its_plots(self):
        self.assertIn(self.run_result.returncode, (0, 1), self.run_result.stderr)
        for name in EXPECTED_PANELS:
            self.assertIn(os.path.join(self.out, name), self.run_result.stderr)

    def test_no_partial_file_is_left_beside_the_plots(self):
        # Each PNG is written under a temporary name and renamed when complete.
        left = [n for n in os.listdir(self.out) if ".partial" in n]
        self.assertEqual(left, [])

    def test_pngs_are_non_empty_pictures_with_the_expected_panels(self):
        for name, panels in EXPECTED_PANELS.items():
            path = os.path.join(self.out, name)
            self.assertTrue(os.path.exists(path), path)
            self.assertGreater(os.path.getsize(path), 20000, path)
            with Image.open(path) as image:
                self.assertEqual(image.format, "PNG")
                self.assertGreaterEqual(image.width, 800)
                self.assertGreaterEqual(image.height, 400)
                self.assertEqual(image.text["avalon:panels"].split(";"), panels, path)
                # Not a blank canvas: many distinct colours (lines, shading, text).
                colours = image.convert("RGB").getcolors(maxcolors=1 << 20)
                self.assertGreater(len(colours), 50, path)

    def spans_of(self, path):
        with Image.open(path) as image:
            spans = json.loads(image.text["avalon:phases"])
        first = {}
        for phase, start, end in spans:
            self.assertLessEqual(start, end)
            first.setdefault(phase, (start, end))
        return first

    def test_shaded_phases_match_the_summarys_phase_times(self):
        # avalon-sim hands the plots its summary: the shading starts at the summary's times (to
        # its two decimals), every phase reached is shaded, even SEATED's 0.01 s.
        reached = summary_phase_times(self.summary)
        reached.pop("FREE", None)
        self.assertIn("SEATED", reached, self.summary)  # the scenario must dock to test this
        for name in EXPECTED_PANELS:
            first = self.spans_of(os.path.join(self.out, name))
            self.assertEqual(set(first), set(reached), name)
            for phase, t in reached.items():
                self.assertAlmostEqual(first[phase][0], t, delta=0.005, msg=phase)

    def test_phases_from_the_csv_alone_agree_with_the_summary(self):
        # Without the summary the phases come from the CSV's phase column, sampled every 0.1 s:
        # each phase shows in the first row at or after the summary's time, and every phase that
        # lasted longer than a sample interval shows.
        out = os.path.join(WORK, "from_csv")
        run = subprocess.run([sys.executable, SCRIPT, os.path.join(self.out, "telemetry.csv"), out],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        reached = summary_phase_times(self.summary)
        reached.pop("FREE", None)
        from_summary = self.spans_of(os.path.join(self.out, "motion.png"))
        first = self.spans_of(os.path.join(out, "motion.png"))
        self.assertTrue(set(first) <= set(reached), first)
        for phase, t in reached.items():
            start, end = from_summary[phase]
            if end - start > TELEMETRY_INTERVAL + 1e-6:
                self.assertIn(phase, first)
            if phase in first:
                self.assertGreaterEqual(first[phase][0], t - 1e-6, phase)
                self.assertLessEqual(first[phase][0], t + TELEMETRY_INTERVAL + 1e-6, phase)

    def test_a_malformed_csv_is_an_error_naming_file_and_line(self):
        bad = os.path.join(WORK, "bad.csv")
        with open(os.path.join(self.out, "telemetry.csv")) as f:
            lines = f.readlines()[:5]
        fields = lines[3].split(",")
        fields[4] = "x" + fields[4]  # north_m
        lines[3] = ",".join(fields)
        with open(bad, "w") as f:
            f.writelines(lines)
        run = subprocess.run([sys.executable, SCRIPT, bad, os.path.join(WORK, "bad")],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 2)
        self.assertIn(bad + ":4:", run.stderr)
        self.assertIn("not a number", run.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
