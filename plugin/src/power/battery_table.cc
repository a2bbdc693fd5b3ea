#include "power/battery_table.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "avalon/power/battery.h"

namespace avalon::internal {

void ReadBattery(const ConfigTable& root, Vehicle* vehicle) {
  const std::optional<ConfigTable> found = root.FindTable("battery");
  if (!found) return;
  const ConfigTable& t = *found;
  BatterySettings s;
  s.name = t.GetString("name", s.name);
  s.capacity = t.GetPositive("capacity_kWh", s.capacity / 3.6e6) * 3.6e6;
  // Each range is checked here, at its key, so the message names the line.
  auto fraction = [&](const char* key, double fallback, bool zero_ok, bool one_ok) {
    const double v = t.GetDouble(key, fallback);
    if (!((zero_ok ? v >= 0 : v > 0) && (one_ok ? v <= 1 : v < 1)))
      t.Fail(key,
             std::string("must be in ") + (zero_ok ? "[0, " : "(0, ") + (one_ok ? "1]" : "1)"));
    return v;
  };
  s.initial_charge = fraction("initial_charge", s.initial_charge, false, true);
  s.reserve = fraction("reserve", s.reserve, true, false);
  if (s.reserve >= s.initial_charge) t.Fail("reserve", "must be below initial_charge");
  s.hotel_load = t.GetNonNegative("hotel_load", s.hotel_load);
  s.motor_efficiency = fraction("motor_efficiency", s.motor_efficiency, false, true);
  s.pump_efficiency = fraction("pump_efficiency", s.pump_efficiency, false, true);
  s.trim_pump_power = t.GetNonNegative("trim_pump_power", s.trim_pump_power);
  t.CheckNoUnknownKeys();
  for (const auto& other : vehicle->effectors) {
    if (other->name() == s.name) t.Fail("name", "an actuator has this name");
  }
  std::unique_ptr<Battery> battery;
  try {
    battery = std::make_unique<Battery>(s);
  } catch (const std::invalid_argument& e) {
    t.FailTable(e.what());
  }
  battery->Connect(vehicle->effectors, vehicle->roles.propulsion);
  vehicle->effectors.push_back(std::move(battery));
}

}  // namespace avalon::internal
