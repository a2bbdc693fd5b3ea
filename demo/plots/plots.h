// Plots of a run: the demo and avalon-sim hand their telemetry CSV to plot_run.py (matplotlib),
// which writes motion.png, actuators.png and mating.png with the mating phases shaded.
#pragma once

#include <string>
#include <vector>

namespace avalon {

/// The plotting script: $AVALON_PLOT_SCRIPT if set, else the source tree's demo/plots/plot_run.py,
/// else the installed copy (share/avalon/plot_run.py).
std::string PlotScriptPath();

/// Runs `python3 plot_run.py telemetry_csv out_dir --summary summary --title title` and waits for
/// it (the summary's events give the exact phase times; Debian's
/// /usr/bin/python3 when there is one, or $AVALON_PYTHON). Its own
/// messages go to stderr. Returns the PNGs written (out_dir/motion.png, actuators.png,
/// mating.png). Throws std::runtime_error naming the script and its exit status when python3 is
/// missing, the script fails (a malformed CSV, no matplotlib) or a PNG is not there afterwards.
std::vector<std::string> WritePlots(const std::string& telemetry_csv, const std::string& summary,
                                    const std::string& out_dir, const std::string& title);

}  // namespace avalon
