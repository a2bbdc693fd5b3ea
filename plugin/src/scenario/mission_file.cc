#include "scenario/mission_file.h"

#include <algorithm>
#include <cstdint>

namespace avalon::internal {
namespace {

int Count(const ConfigTable& t, std::string_view key, int fallback, int lo, int hi) {
  const std::int64_t n = t.GetInt(key, fallback);
  if (n < lo || n > hi) {
    t.Fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return int(n);
}

}  // namespace

MissionSettings ReadMissionSettings(const ConfigTable& t) {
  MissionSettings m;
  m.crew = Count(t, "crew", m.crew, 1, 1000);
  m.capacity = Count(t, "capacity", m.capacity, 1, 1000);
  m.transit_speed = t.GetPositive("transit_speed", m.transit_speed);
  m.approach_speed = t.GetPositive("approach_speed", m.approach_speed);
  m.slow_distance = t.GetPositive("slow_distance", m.slow_distance);
  m.approach_distance = t.GetPositive("approach_distance", m.approach_distance);
  if (m.approach_distance > m.slow_distance) {
    t.Fail("approach_distance", "must not exceed slow_distance");
  }
  m.aim_astern = t.GetNonNegative("aim_astern", m.aim_astern);
  m.aim_height = t.GetPositive("aim_height", m.aim_height);
  m.heading_interval = t.GetPositive("heading_interval", m.heading_interval);
  m.drain_trunk_time = t.GetNonNegative("drain_trunk_time", m.drain_trunk_time);
  m.open_hatches_time = t.GetNonNegative("open_hatches_time", m.open_hatches_time);
  m.close_hatches_time = t.GetNonNegative("close_hatches_time", m.close_hatches_time);
  m.mother_speed = t.GetNonNegative("mother_speed", m.mother_speed);
  m.start_seal_within = t.GetPositive("start_seal_within", m.start_seal_within);
  m.mother_seat = t.GetString("mother_seat", m.mother_seat);
  m.rescue_seat = t.GetString("rescue_seat", m.rescue_seat);
  m.neutral_tolerance = t.GetPositive("neutral_tolerance", m.neutral_tolerance);
  t.CheckNoUnknownKeys();
  return m;
}

}  // namespace avalon::internal
