#include "render/instruments.h"

#include <algorithm>
#include <cstdio>

namespace avalon {

std::vector<std::pair<std::string, std::string>> RemoteEntityFields(const RemoteEntityRow& row) {
  char text[160];
  std::vector<std::pair<std::string, std::string>> fields;
  fields.emplace_back("Marking", row.marking.empty() ? "(none)" : row.marking);
  fields.emplace_back("Entity type", row.entity_type);
  std::snprintf(text, sizeof text, "N %.1f  E %.1f  depth %.1f m", row.north, row.east, row.depth);
  fields.emplace_back("Position", text);
  std::snprintf(text, sizeof text, "roll %+.1f  pitch %+.1f  heading %.1f deg", row.roll_deg,
                row.pitch_deg, row.heading_deg);
  fields.emplace_back("Attitude", text);
  std::snprintf(text, sizeof text, "%.2f m/s", row.speed);
  fields.emplace_back("Speed", text);
  fields.emplace_back("Dead reckoning", row.dead_reckoning);
  std::snprintf(text, sizeof text, "%.1f s ago", row.since_heard);
  fields.emplace_back("Last heard", text);
  std::snprintf(text, sizeof text, "%.2f m", row.ghost_error);
  fields.emplace_back("Ghost error", text);
  return fields;
}

void StripChart::Push(float value) {
  values_[next_] = value;
  next_ = (next_ + 1) % kCapacity;
  size_ = std::min(size_ + 1, kCapacity);
}

void StripChart::Clear() {
  next_ = 0;
  size_ = 0;
}

float StripChart::Min() const {
  if (size_ == 0) return 0;
  float lo = (*this)[0];
  for (std::size_t i = 1; i < size_; ++i) lo = std::min(lo, (*this)[i]);
  return lo;
}

float StripChart::Max() const {
  if (size_ == 0) return 0;
  float hi = (*this)[0];
  for (std::size_t i = 1; i < size_; ++i) hi = std::max(hi, (*this)[i]);
  return hi;
}

}  // namespace avalon
