// Flight recordings: every operator input of a flight (operator_command.h), with the substep at
// which it reached the runner, so that the flight can be replayed bit for bit
// (ScenarioRunner::SetReplay; `avalon-sim --replay FILE`, `avalon-demo --replay FILE`). The format
// is plain text, versioned, one record a line (docs/flight-recorder.md):
//
//   avalon-flight-recording 1
//   scenario /abs/path/assets/scenarios/moving_target.toml
//   scenario_fnv1a64 5f0c2e6f4b1d9a73
//   substeps_per_second 240
//   input 1200 submarine_course_right
//   input 1200 propulsor_rpm_up
//   end 14400
//
// `input S NAME`: the command NAME was applied before substep S (S substeps had run), in file
// order among equal S. `end N`: the flight stopped after N substeps; a file without it is
// truncated and refused. Blank lines and lines starting with '#' are comments.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/scenario/operator_command.h"

namespace avalon {

struct Scenario;

inline constexpr int kFlightRecordingVersion = 1;
/// The longest flight a recording may ask for: 10⁹ substeps (48 days at 240 Hz).
inline constexpr long long kMaxRecordedSubsteps = 1000000000LL;

struct RecordedInput {
  long long substep = 0;  ///< substeps run before the input applied, >= 0
  OperatorCommand command = OperatorCommand::kPropulsorStop;
};

struct FlightRecording {
  std::filesystem::path scenario;          ///< the scenario file flown (absolute when written)
  std::uint64_t scenario_fingerprint = 0;  ///< FNV-1a 64 of its bytes (ScenarioFingerprint)
  int substeps_per_second = 240;
  std::vector<RecordedInput> inputs;  ///< in the order applied (substeps non-decreasing)
  long long end_substep = 0;          ///< substeps run when the flight stopped, >= 1
};

/// FNV-1a (64-bit) of a file's bytes: the identity of the scenario a recording was flown in.
/// Throws ConfigError naming the file if it cannot be read.
std::uint64_t ScenarioFingerprint(const std::filesystem::path& scenario_file);

/// Writes the recording in the format above (the caller makes the file safe, e.g. OutputFile).
void WriteFlightRecording(const FlightRecording& recording, std::ostream& out);

/// Reads a recording. Throws ConfigError naming file, line and field for a wrong or missing
/// header or version, an unknown or display command, a substep that is negative, decreasing,
/// past `end` or not an integer, a missing `end` (a truncated file), a line over 4096 bytes, or a
/// file over 64 MB. A relative `scenario` path resolves against the recording's folder.
FlightRecording ReadFlightRecording(const std::filesystem::path& path);
/// The same from text; relative scenario paths resolve against `directory`.
FlightRecording ParseFlightRecording(std::string_view text, std::string_view source_name,
                                     const std::filesystem::path& directory = {});

/// Makes `scenario` (loaded from recording.scenario) run the recorded flight: checks that the
/// file's fingerprint and the substep rate match the recording and sets its duration to end at
/// the recorded substep. Throws ConfigError naming the recording and the field that differs.
void PrepareReplay(const FlightRecording& recording, std::string_view recording_name,
                   Scenario* scenario);

}  // namespace avalon
