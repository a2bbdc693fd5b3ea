// The outcome of one sweep run: what a results row holds besides the run's parameters.
#pragma once

#include <optional>
#include <string>

#include "avalon/scenario/runner.h"

namespace avalon::sweep {

struct Outcome {
  bool passed = false;      ///< every criterion of the scenario held
  std::string final_phase;  ///< mating phase at the end ("SEALED", ...)
  /// A few words for the envelope plot's colours, the first that describes the run: "pass",
  /// "hard landing", "mating failed", "no landing", "late" (reached the phase after the time
  /// limit), else the first failed criterion ("never reached SEALED", "hull contact", ...).
  std::string category;
  std::string reason;          ///< the mating failure, else the failed criteria ("; "), else ""
  bool landed = false;         ///< the rim touched the seat
  double landing_speed = 0;    ///< rim speed along the seat normal at touch-down [m/s]
  bool hard_landing = false;   ///< landing_speed above the mating's hard-landing speed
  double peak_impulse = 0;     ///< largest DSRV contact impulse of any substep [N·s]
  double landing_impulse = 0;  ///< peak rim–seat impulse of the first second [N·s]
  double time_to_seal = -1;    ///< first entry into SEALED [s], < 0 if never
  double min_clearance = 0;    ///< DSRV hull to submarine [m]
};

Outcome OutcomeOf(const ScenarioSummary& summary);

/// One line of text (no newline) that carries an outcome between processes exactly: numbers as
/// hexadecimal floating point, so decoding gives the same bits.
std::string Encode(const Outcome& outcome);
/// nullopt for a line that Encode did not write.
std::optional<Outcome> Decode(const std::string& line);

}  // namespace avalon::sweep
