#include "avalon/dis/fault_transport.h"

#include <cmath>

#include "avalon/error.h"

namespace avalon {
namespace {

constexpr const char* kWhere = "network faults";

void RequireProbability(double p, const char* field) {
  if (!(p >= 0 && p <= 1)) throw ConfigError(kWhere, 0, field, "must be a probability in [0, 1]");
}

void RequireTime(double t, const char* field) {
  if (!std::isfinite(t) || t < 0) throw ConfigError(kWhere, 0, field, "must be finite and >= 0");
}

const NetworkFaults& Checked(const NetworkFaults& f) {
  RequireProbability(f.loss, "loss");
  RequireProbability(f.reorder, "reorder");
  RequireProbability(f.duplication, "duplication");
  RequireTime(f.delay, "delay");
  RequireTime(f.reorder_delay, "reorder_delay");
  RequireTime(f.duplicate_delay, "duplicate_delay");
  if (!std::isfinite(f.outage_start)) {
    throw ConfigError(kWhere, 0, "outage_start", "must be finite");
  }
  if (!std::isfinite(f.outage_end) || f.outage_end < f.outage_start) {
    throw ConfigError(kWhere, 0, "outage_end", "must be finite and >= outage_start");
  }
  return f;
}

}  // namespace

FaultyLink::FaultyLink(const NetworkFaults& faults) : faults_(Checked(faults)), rng_(faults.seed) {}

void FaultyLink::Send(const std::uint8_t* data, std::size_t size, double now) {
  ++statistics_.sent;
  // Draw every decision for every datagram, so that one fault's probability does not change which
  // datagrams another fault hits.
  const bool lost = uniform_(rng_) < faults_.loss;
  const bool held_back = uniform_(rng_) < faults_.reorder;
  const bool duplicated = uniform_(rng_) < faults_.duplication;
  if (now >= faults_.outage_start && now < faults_.outage_end) {
    ++statistics_.lost;
    ++statistics_.outage;
    return;
  }
  if (lost) {
    ++statistics_.lost;
    return;
  }
  double due = now + faults_.delay;
  if (held_back) {
    due += faults_.reorder_delay;
    ++statistics_.reordered;
  }
  Queue(data, size, due);
  if (duplicated) {
    Queue(data, size, due + faults_.duplicate_delay);
    ++statistics_.duplicated;
  }
}

void FaultyLink::Queue(const std::uint8_t* data, std::size_t size, double due) {
  in_flight_.push_back({due, next_order_++, std::vector<std::uint8_t>(data, data + size)});
  std::push_heap(in_flight_.begin(), in_flight_.end(), Later);
}

}  // namespace avalon
