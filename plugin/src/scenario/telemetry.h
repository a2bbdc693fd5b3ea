// The runner's CSV telemetry: a header naming the columns, then one row every
// `telemetry_interval` of the scenario. Columns (docs/docking.md): time, phase, guidance mode and
// stage, NED position, φ θ ψ, ν, ν_r, mass, submarine pose and speed, rim height/tilt/offset, rim
// contacts and impulse, skirt water, ΔP, hold-down, leak, clearance, desired wrench, each
// thruster's fraction (f_<name>), each trim split (trim_<name>), and with a [battery] the
// energy left and the draw (battery_Wh, battery_W). Every double is written with
// %.17g, so equal runs give byte-equal files.
#pragma once

#include <iosfwd>

#include "scenario/docking_world.h"

namespace avalon {
class ScenarioRunner;
}

namespace avalon::internal {

class TelemetryWriter {
 public:
  /// Writes to `out` from now on, starting with the header; nullptr stops. Not owned.
  void Start(std::ostream* out, const ScenarioRunner& runner);
  /// After a substep: writes a row if one is due at the runner's time. Allocation-free apart
  /// from the stream's own I/O.
  void Sample(const ScenarioRunner& runner, const DockingContacts& contacts);

 private:
  void WriteRow(const ScenarioRunner& runner, const DockingContacts& contacts);

  std::ostream* out_ = nullptr;
  double next_ = 0;  // time of the next row [s]
};

}  // namespace avalon::internal
