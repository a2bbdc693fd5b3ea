#include "avalon/scenario/flight_recording.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>

#include "avalon/error.h"
#include "avalon/scenario/scenario.h"

namespace avalon {
namespace {

constexpr std::string_view kMagic = "avalon-flight-recording";
constexpr std::size_t kMaxLine = 4096;
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

// FNV-1a, 64-bit (Fowler, Noll and Vo): offset basis and prime of the published algorithm.
constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

std::string ReadAll(const std::filesystem::path& path, std::string_view what) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
    throw ConfigError(path.string(), 0, "",
                      std::string("cannot read ") + std::string(what) + ": " + ec.message());
  if (size > kMaxFileBytes) {
    throw ConfigError(path.string(), 0, "", std::string(what) + " larger than 64 MB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), 0, "", std::string("cannot open ") + std::string(what));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw ConfigError(path.string(), 0, "", std::string("cannot read ") + std::string(what));
  return text;
}

// A non-negative decimal integer, the whole word; false otherwise.
bool ParseCount(std::string_view word, long long* value) {
  if (word.empty() || word.size() > 19) return false;
  for (char c : word) {
    if (c < '0' || c > '9') return false;
  }
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), *value);
  return ec == std::errc() && end == word.data() + word.size();
}

// The line's words, split at spaces and tabs.
std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::uint64_t ScenarioFingerprint(const std::filesystem::path& scenario_file) {
  const std::string bytes = ReadAll(scenario_file, "scenario file");
  std::uint64_t h = kFnvOffset;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kFnvPrime;
  }
  return h;
}

void WriteFlightRecording(const FlightRecording& r, std::ostream& out) {
  char fingerprint[17];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx",
                static_cast<unsigned long long>(r.scenario_fingerprint));
  out << kMagic << ' ' << kFlightRecordingVersion << '\n'
      << "# Avalon flight recording: operator inputs by substep (docs/flight-recorder.md)\n"
      << "scenario " << r.scenario.string() << '\n'
      << "scenario_fnv1a64 " << fingerprint << '\n'
      << "substeps_per_second " << r.substeps_per_second << '\n';
  for (const RecordedInput& input : r.inputs) {
    out << "input " << input.substep << ' ' << OperatorCommandName(input.command) << '\n';
  }
  out << "end " << r.end_substep << '\n';
}

FlightRecording ReadFlightRecording(const std::filesystem::path& path) {
  return ParseFlightRecording(ReadAll(path, "flight recording"), path.string(), path.parent_path());
}

FlightRecording ParseFlightRecording(std::string_view text, std::string_view source_name,
                                     const std::filesystem::path& directory) {
  const std::string source(source_name);
  FlightRecording r;
  bool have_header = false, have_scenario = false, have_fingerprint = false, have_rate = false,
       have_end = false;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const bool complete_line = eol != std::string_view::npos;
    if (!complete_line) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    auto fail = [&](std::string_view field, const std::string& message) {
      throw ConfigError(source, line_number, std::string(field), message);
    };
    if (line.size() > kMaxLine) fail("", "line longer than 4096 bytes");
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    for (char c : line) {
      if (c == '\0' || (static_cast<unsigned char>(c) < 0x20 && c != '\t')) {
        fail("", "control character in the recording");
      }
    }
    const std::vector<std::string_view> words = Words(line);
    if (words.empty() || words.front().front() == '#') continue;
    const std::string_view key = words.front();
    if (!have_header) {
      if (key != kMagic) {
        fail("header", "not a flight recording (the first line must be \"" + std::string(kMagic) +
                           " " + std::to_string(kFlightRecordingVersion) + "\")");
      }
      long long version = 0;
      if (words.size() != 2 || !ParseCount(words[1], &version))
        fail("version", "must be an integer");
      if (version != kFlightRecordingVersion) {
        fail("version", "version " + std::string(words[1]) +
                            " is not supported (this build reads " +
                            std::to_string(kFlightRecordingVersion) + ")");
      }
      have_header = true;
      continue;
    }
    if (have_end) fail(key, "nothing may follow `end`");
    if (key == "scenario") {
      // The rest of the line, which may hold spaces.
      const std::size_t at = line.find("scenario") + 8;
      std::string_view rest = line.substr(at);
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
      if (rest.empty()) fail("scenario", "needs the scenario file's path");
      const std::filesystem::path file{std::string(rest)};
      r.scenario = file.is_absolute() || directory.empty() ? file : directory / file;
      have_scenario = true;
    } else if (key == "scenario_fnv1a64") {
      const std::string_view hex = words.size() == 2 ? words[1] : std::string_view();
      const auto [end, ec] =
          std::from_chars(hex.data(), hex.data() + hex.size(), r.scenario_fingerprint, 16);
      if (hex.empty() || hex.size() > 16 || ec != std::errc() || end != hex.data() + hex.size()) {
        fail("scenario_fnv1a64", "must be up to 16 hexadecimal digits");
      }
      have_fingerprint = true;
    } else if (key == "substeps_per_second") {
      long long rate = 0;
      if (words.size() != 2 || !ParseCount(words[1], &rate) || rate < 1 || rate > 100000) {
        fail("substeps_per_second", "must be an integer in [1, 100000]");
      }
      r.substeps_per_second = int(rate);
      have_rate = true;
    } else if (key == "input") {
      if (words.size() != 3) fail("input", "must be `input SUBSTEP COMMAND`");
      RecordedInput input;
      if (!ParseCount(words[1], &input.substep) || input.substep > kMaxRecordedSubsteps) {
        fail("input.substep",
             "must be an integer in [0, 1e9], not '" + std::string(words[1]) + "'");
      }
      if (!r.inputs.empty() && input.substep < r.inputs.back().substep) {
        fail("input.substep", "substeps must not decrease (" + std::string(words[1]) + " after " +
                                  std::to_string(r.inputs.back().substep) + ")");
      }
      const std::optional<OperatorCommand> command = ParseOperatorCommand(words[2]);
      if (!command) fail("input.command", "unknown command '" + std::string(words[2]) + "'");
      if (!IsVehicleCommand(*command)) {
        fail("input.command",
             "'" + std::string(words[2]) + "' is a display command, not a recorded input");
      }
      input.command = *command;
      r.inputs.push_back(input);
    } else if (key == "end") {
      if (words.size() != 2 || !ParseCount(words[1], &r.end_substep) || r.end_substep < 1 ||
          r.end_substep > kMaxRecordedSubsteps) {
        fail("end", "must be an integer in [1, 1e9]");
      }
      if (!r.inputs.empty() && r.inputs.back().substep > r.end_substep) {
        fail("end", "the flight ends before its last input (substep " +
                        std::to_string(r.inputs.back().substep) + ")");
      }
      if (!complete_line) fail("end", "the file ends inside its last line (truncated)");
      have_end = true;
    } else {
      fail(key, "unknown record '" + std::string(key) +
                    "' (scenario, scenario_fnv1a64, substeps_per_second, input, end)");
    }
  }
  ++line_number;
  auto missing = [&](bool have, std::string_view field, const std::string& message) {
    if (!have) throw ConfigError(source, line_number, std::string(field), message);
  };
  missing(have_header, "header", "empty file: not a flight recording");
  missing(have_scenario, "scenario", "missing");
  missing(have_fingerprint, "scenario_fnv1a64", "missing");
  missing(have_rate, "substeps_per_second", "missing");
  missing(have_end, "end", "missing: the recording is truncated (a flight ends with `end N`)");
  return r;
}

void PrepareReplay(const FlightRecording& recording, std::string_view recording_name,
                   Scenario* scenario) {
  const std::string source(recording_name);
  const std::uint64_t fingerprint = ScenarioFingerprint(recording.scenario);
  if (fingerprint != recording.scenario_fingerprint) {
    throw ConfigError(source, 0, "scenario_fnv1a64",
                      "the scenario file " + recording.scenario.string() +
                          " has changed since the flight was recorded");
  }
  if (scenario->substeps_per_second != recording.substeps_per_second) {
    throw ConfigError(source, 0, "substeps_per_second",
                      "the recording has " + std::to_string(recording.substeps_per_second) +
                          ", the scenario " + std::to_string(scenario->substeps_per_second));
  }
  scenario->duration = double(recording.end_substep) / recording.substeps_per_second;
}

}  // namespace avalon
