// libFuzzer target for the flight-recording parser (ParseFlightRecording): the input is the text
// of a recording. The only acceptable outcomes are a recording that keeps the format's promises
// (substeps within [0, end], non-decreasing, vehicle commands only) or a ConfigError naming the
// file; a crash, a sanitizer report, another exception or a hang is a fault. docs/reliability.md.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "avalon/error.h"
#include "avalon/scenario/flight_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const avalon::FlightRecording r = avalon::ParseFlightRecording(text, "fuzz.txt");
    if (r.end_substep < 1 || r.end_substep > avalon::kMaxRecordedSubsteps) std::abort();
    if (r.substeps_per_second < 1) std::abort();
    long long last = 0;
    for (const avalon::RecordedInput& input : r.inputs) {
      if (input.substep < last || input.substep > r.end_substep) std::abort();
      if (!avalon::IsVehicleCommand(input.command)) std::abort();
      last = input.substep;
    }
  } catch (const avalon::ConfigError&) {
  }
  return 0;
}
