// libFuzzer target for the vehicle-file parser (ParseVehicleModel): the input is the text of a
// vehicle file. The only acceptable outcomes are a model that passes the library's own check
// (ValidateVehicleModel) or a ConfigError naming the file; a crash, a sanitizer report, another
// exception or a hang is a fault. docs/reliability.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "avalon/error.h"
#include "avalon/vehicle_file.h"
#include "avalon/vehicle_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const avalon::VehicleModel model = avalon::ParseVehicleModel(text, "fuzz.toml");
    // What the parser accepted, the library must accept too (its exception escapes: a fault).
    avalon::ValidateVehicleModel(model);
  } catch (const avalon::ConfigError&) {
  }
  return 0;
}
