// libFuzzer target for the scenario parser (ParseScenario): the input is the text of a scenario
// file, its relative paths resolved against assets/scenarios. The only acceptable outcomes are a
// scenario or a ConfigError naming the file; a crash, a sanitizer report, another exception or a
// hang is a fault. docs/reliability.md.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "avalon/error.h"
#include "avalon/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const avalon::Scenario s =
        avalon::ParseScenario(text, "fuzz.toml", AVALON_FUZZ_ASSETS_DIR "/scenarios");
    if (!std::isfinite(s.duration) || !(s.duration > 0)) std::abort();
    for (size_t i = 1; i < s.timeline.size(); ++i) {
      if (s.timeline[i].time < s.timeline[i - 1].time) std::abort();
    }
  } catch (const avalon::ConfigError&) {
  }
  return 0;
}
