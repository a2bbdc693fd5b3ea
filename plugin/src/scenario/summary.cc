#include "avalon/scenario/summary.h"

#include <cstdio>
#include <ostream>

namespace avalon {

std::vector<std::string> FailedCriteria(const ScenarioCriteria& c, const ScenarioSummary& r,
                                        int rescuees) {
  std::vector<std::string> failed;
  auto fail = [&](const std::string& why) { failed.push_back(why); };
  char text[256];
  if (c.reach) {
    const double t = r.phase_times[int(*c.reach)];
    if (t < 0) {
      std::snprintf(text, sizeof text, "never reached %s", MatingPhaseName(*c.reach).data());
      fail(text);
    } else if (t > c.within) {
      std::snprintf(text, sizeof text, "reached %s at %.1f s, later than %.1f s",
                    MatingPhaseName(*c.reach).data(), t, c.within);
      fail(text);
    }
  }
  if (c.avoid && r.phase_times[int(*c.avoid)] >= 0) {
    std::snprintf(text, sizeof text, "entered %s at %.1f s", MatingPhaseName(*c.avoid).data(),
                  r.phase_times[int(*c.avoid)]);
    fail(text);
  }
  if (c.hard_landing && *c.hard_landing != r.hard_landing) {
    fail(*c.hard_landing ? "expected a hard landing" : "hard landing");
  }
  if (c.mating_failure && *c.mating_failure != r.mating_failed) {
    fail(*c.mating_failure ? "expected the mating to fail" : "mating failed: " + r.mating_failure);
  }
  if (!c.failure_contains.empty() &&
      r.mating_failure.find(c.failure_contains) == std::string::npos) {
    fail("failure reason does not mention '" + c.failure_contains + "'");
  }
  if (c.lift_clear && *c.lift_clear != r.lifted_clear) {
    fail(*c.lift_clear ? "did not lift clear of the seat" : "lifted clear of the seat");
  }
  if (c.min_clearance && r.min_clearance < *c.min_clearance) {
    std::snprintf(text, sizeof text, "hull clearance %.3f m below %.3f m", r.min_clearance,
                  *c.min_clearance);
    fail(text);
  }
  if (c.contact && *c.contact != r.hull_contact) {
    fail(*c.contact ? "the hull never touched the submarine" : "the hull touched the submarine");
  }
  if (c.max_rescuees_short && rescuees - r.rescuees_aboard > *c.max_rescuees_short) {
    std::snprintf(text, sizeof text, "only %d of %d rescuees aboard", r.rescuees_aboard, rescuees);
    fail(text);
  }
  return failed;
}

std::string BatteryFlatReason(const ScenarioSummary& r) {
  constexpr double kWh = 3.6e6;
  const EnergyUse& e = r.energy_drawn;
  char text[320];
  std::snprintf(text, sizeof text,
                "battery flat at %.1f s: it had %.2f kWh usable; drawn %.2f kWh (propulsion %.2f, "
                "thrusters %.2f, pumps %.2f, hotel %.2f, skirt pump %.2f kWh)",
                r.battery_flat_time, r.battery_capacity / kWh, e.total() / kWh, e.propulsion / kWh,
                e.thrusters / kWh, e.pumps / kWh, e.hotel / kWh, e.external / kWh);
  return text;
}

void WriteSummary(const ScenarioSummary& r, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "scenario: %s\noutcome: %s\n", r.name.c_str(),
                r.passed ? "PASS" : "FAIL");
  out << line;
  for (const std::string& why : r.failed_criteria) out << "  failed: " << why << "\n";
  std::snprintf(line, sizeof line, "simulated: %.2f s\nfinal phase: %s\n", r.time,
                MatingPhaseName(r.final_phase).data());
  out << line << "phase times:\n";
  for (int i = 0; i < kMatingPhaseCount; ++i) {
    if (r.phase_times[i] < 0) {
      std::snprintf(line, sizeof line, "  %-11s -\n", MatingPhaseName(MatingPhase(i)).data());
    } else {
      std::snprintf(line, sizeof line, "  %-11s %8.2f s\n", MatingPhaseName(MatingPhase(i)).data(),
                    r.phase_times[i]);
    }
    out << line;
  }
  if (r.landed) {
    std::snprintf(line, sizeof line, "landing: %.3f m/s%s, impulse %.1f N*s\n", r.landing_speed,
                  r.hard_landing ? " (HARD LANDING)" : "", r.landing_impulse);
  } else {
    std::snprintf(line, sizeof line, "landing: none\n");
  }
  out << line;
  std::snprintf(line, sizeof line,
                "peak contact impulse: %.1f N*s\nminimum clearance: %.3f m%s\n"
                "rescuees aboard: %d\nlifted clear: %s\n",
                r.peak_contact_impulse, r.min_clearance, r.hull_contact ? " (hull contact)" : "",
                r.rescuees_aboard, r.lifted_clear ? "yes" : "no");
  out << line;
  if (r.has_battery) {
    constexpr double kWh = 3.6e6;
    const EnergyUse& e = r.energy_drawn;
    std::snprintf(line, sizeof line,
                  "battery: %.3f of %.3f kWh left; drawn %.3f kWh (propulsion %.3f, thrusters "
                  "%.3f, pumps %.3f, hotel %.3f, skirt pump %.3f)%s\n",
                  r.battery_energy / kWh, r.battery_capacity / kWh, e.total() / kWh,
                  e.propulsion / kWh, e.thrusters / kWh, e.pumps / kWh, e.hotel / kWh,
                  e.external / kWh, r.battery_flat_time >= 0 ? " FLAT" : "");
    out << line;
  }
  if (r.mating_failed) out << "mating failure: " << r.mating_failure << "\n";
  out << "events:\n";
  for (const MatingEvent& e : r.events) {
    std::snprintf(line, sizeof line, "  %8.2f s  %-10s -> %-10s  ", e.time,
                  MatingPhaseName(e.from).data(), MatingPhaseName(e.to).data());
    out << line << e.Reason() << "\n";
  }
  for (const std::string& note : r.notes) out << "  note: " << note << "\n";
}

}  // namespace avalon
