#include "outcome.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace avalon::sweep {
namespace {

std::string Hex(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}

// Tabs and newlines separate fields and lines: a reason never carries them.
std::string Clean(std::string text) {
  for (char& c : text) {
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

Outcome OutcomeOf(const ScenarioSummary& summary) {
  Outcome o;
  o.passed = summary.passed;
  o.final_phase = std::string(MatingPhaseName(summary.final_phase));
  o.landed = summary.landed;
  o.landing_speed = summary.landing_speed;
  o.hard_landing = summary.hard_landing;
  o.peak_impulse = summary.peak_contact_impulse;
  o.landing_impulse = summary.landing_impulse;
  o.time_to_seal = summary.phase_times[int(MatingPhase::kSealed)];
  o.min_clearance = summary.min_clearance;
  if (!summary.mating_failure.empty()) {
    o.reason = summary.mating_failure;
  } else {
    for (const std::string& why : summary.failed_criteria) {
      o.reason += (o.reason.empty() ? "" : "; ") + why;
    }
  }
  if (summary.passed) {
    o.category = "pass";
  } else if (summary.hard_landing) {
    o.category = "hard landing";
  } else if (summary.mating_failed) {
    o.category = "mating failed";
  } else if (!summary.landed) {
    o.category = "no landing";
  } else if (!summary.failed_criteria.empty() &&
             summary.failed_criteria.front().rfind("reached ", 0) == 0) {
    o.category = "late";
  } else if (!summary.failed_criteria.empty()) {
    // The criterion's words without its numbers, so that runs that failed alike share a colour.
    std::string words = summary.failed_criteria.front();
    words = words.substr(0, words.find_first_of("-0123456789"));
    while (!words.empty() && words.back() == ' ') words.pop_back();
    if (words.size() > 3 && words.compare(words.size() - 3, 3, " at") == 0) {
      words.resize(words.size() - 3);
    }
    o.category = words.empty() ? "other" : words;
  } else {
    o.category = "other";
  }
  return o;
}

std::string Encode(const Outcome& o) {
  return std::string("outcome\t") + (o.passed ? "1" : "0") + "\t" + Clean(o.final_phase) + "\t" +
         Clean(o.category) + "\t" + Clean(o.reason) + "\t" + (o.landed ? "1" : "0") + "\t" +
         Hex(o.landing_speed) + "\t" + (o.hard_landing ? "1" : "0") + "\t" + Hex(o.peak_impulse) +
         "\t" + Hex(o.landing_impulse) + "\t" + Hex(o.time_to_seal) + "\t" + Hex(o.min_clearance);
}

std::optional<Outcome> Decode(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    f.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  if (f.size() != 12 || f[0] != "outcome") return std::nullopt;
  auto number = [](const std::string& text, double* v) {
    char* end = nullptr;
    *v = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size();
  };
  Outcome o;
  o.passed = f[1] == "1";
  o.final_phase = f[2];
  o.category = f[3];
  o.reason = f[4];
  o.landed = f[5] == "1";
  o.hard_landing = f[7] == "1";
  if (!number(f[6], &o.landing_speed) || !number(f[8], &o.peak_impulse) ||
      !number(f[9], &o.landing_impulse) || !number(f[10], &o.time_to_seal) ||
      !number(f[11], &o.min_clearance)) {
    return std::nullopt;
  }
  return o;
}

}  // namespace avalon::sweep
