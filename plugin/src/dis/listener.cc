#include "avalon/dis/listener.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "avalon/error.h"

namespace avalon {
namespace {

const DisListenerSettings& Checked(const DisListenerSettings& settings) {
  constexpr const char* kWhere = "dis listener settings";
  if (settings.exercise_id == 0) throw ConfigError(kWhere, 0, "exercise_id", "must be in 1..255");
  if (settings.max_entities < 1) throw ConfigError(kWhere, 0, "max_entities", "must be >= 1");
  if (settings.max_datagrams_per_poll < 1) {
    throw ConfigError(kWhere, 0, "max_datagrams_per_poll", "must be >= 1");
  }
  if (!(settings.max_jitter >= 0) || !std::isfinite(settings.max_jitter)) {
    throw ConfigError(kWhere, 0, "max_jitter", "must be finite and >= 0");
  }
  Ghost check(settings.ghost);  // throws for a bad timeout or blend time
  (void)check;
  return settings;
}

// Fossen's z-y-x roll, pitch, yaw of R_NS (the same convention as avalon::EulerAngles).
EulerAngles ZyxEuler(const Matrix3& R) {
  EulerAngles e;
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  e.pitch = std::asin(s);
  if (std::fabs(s) < 1.0 - 1e-12) {
    e.roll = std::atan2(R(2, 1), R(2, 2));
    e.yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    e.roll = 0;
    e.yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return e;
}

// DIS timestamps count 2^31 units per hour in bits 31..1 and wrap every hour: `next` is newer
// than `last` when it is ahead by less than half an hour.
bool IsNewer(std::uint32_t next, std::uint32_t last) {
  const std::uint32_t ahead = ((next >> 1) - (last >> 1)) & 0x7FFFFFFFu;
  return ahead != 0 && ahead < 0x40000000u;
}

}  // namespace

DisListener::DisListener(const DisListenerSettings& settings, NoSocket)
    : settings_(Checked(settings)), frame_(settings.origin) {
  entities_.reserve(std::size_t(settings.max_entities));
  ghosts_.reserve(std::size_t(settings.max_entities));
  lag_floor_.reserve(std::size_t(settings.max_entities));
}

DisListener::DisListener(const DisListenerSettings& settings) : DisListener(settings, NoSocket{}) {
  UdpSettings udp = settings.udp;
  udp.receive = true;
  socket_.emplace_back(udp);
}

DisListener DisListener::WithoutSocket(const DisListenerSettings& settings) {
  return DisListener(settings, NoSocket{});
}

std::uint16_t DisListener::local_port() const {
  return socket_.empty() ? 0 : socket_.front().local_port();
}

void DisListener::Poll(double now) {
  if (!socket_.empty()) {
    for (int i = 0;; ++i) {
      if (i == settings_.max_datagrams_per_poll) {
        ++statistics_.poll_limit_hits;
        break;
      }
      const std::ptrdiff_t n = socket_.front().Receive(buffer_.data(), buffer_.size());
      if (n < 0) break;
      if (std::size_t(n) > kDisMaxPduSize) {
        // Longer than any PDU: the kernel cut it and it cannot be trusted.
        ++statistics_.datagrams;
        ++statistics_.malformed;
        continue;
      }
      Ingest(buffer_.data(), std::size_t(n), now);
    }
  }
  Refresh(now);
}

void DisListener::Ingest(const std::uint8_t* data, std::size_t size, double now) {
  ++statistics_.datagrams;
  if (data == nullptr || !std::isfinite(now)) {
    ++statistics_.malformed;
    return;
  }
  // A datagram may carry several PDUs back to back (IEEE 1278.1-2012 §5.4.3 PDU bundling).
  std::size_t offset = 0;
  while (offset < size) {
    DisPduHeader header;
    const std::uint8_t* pdu_data = data + offset;
    const std::size_t remaining = size - offset;
    if (DecodePduHeader(pdu_data, remaining, &header) != DecodeStatus::kOk ||
        header.length < kDisPduHeaderSize || header.length > remaining) {
      ++statistics_.malformed;
      return;
    }
    offset += header.length;
    if (header.pdu_type != kDisPduTypeEntityState) {
      ++statistics_.other_pdu_types;
      continue;
    }
    if (header.exercise_id != settings_.exercise_id) {
      ++statistics_.other_exercise;
      continue;
    }
    if (DecodeEntityState(pdu_data, header.length, &pdu_) != DecodeStatus::kOk) {
      ++statistics_.malformed;
      continue;
    }
    if (FindImplausibleField(pdu_) != nullptr) {
      ++statistics_.implausible;
      continue;
    }
    if (settings_.ignore_own && pdu_.entity_id.site == settings_.own_site &&
        pdu_.entity_id.application == settings_.own_application) {
      ++statistics_.own;
      continue;
    }
    if (!settings_.accepted_sites.empty() &&
        std::find(settings_.accepted_sites.begin(), settings_.accepted_sites.end(),
                  pdu_.entity_id.site) == settings_.accepted_sites.end()) {
      ++statistics_.other_site;
      continue;
    }
    Apply(pdu_, now);
  }
}

void DisListener::Apply(const EntityStatePdu& pdu, double now) {
  std::size_t index = 0;
  while (index < entities_.size() && entities_[index].id != pdu.entity_id) ++index;
  // Only a newer PDU moves a Ghost; a deactivation may carry the last update's timestamp.
  if (index < entities_.size()) {
    const std::uint32_t last = entities_[index].timestamp;
    const bool deactivation = (pdu.appearance & kAppearanceDeactivated) != 0;
    if (deactivation ? IsNewer(last, pdu.timestamp) : !IsNewer(pdu.timestamp, last)) {
      ++statistics_.stale;
      return;
    }
  }
  if (pdu.appearance & kAppearanceDeactivated) {
    if (index < entities_.size()) {
      Remove(index);
      ++statistics_.deactivated;
    }
    ++statistics_.accepted;
    return;
  }
  if (index == entities_.size()) {
    if (entities_.size() >= std::size_t(settings_.max_entities)) {
      ++statistics_.over_capacity;
      return;
    }
    entities_.emplace_back();  // within the reserved capacity: no allocation
    ghosts_.emplace_back(settings_.ghost);
    lag_floor_.push_back(now - DisTimestampSeconds(pdu.timestamp));
    entities_.back().id = pdu.entity_id;
  }
  // The sender's relative timestamps and this station's clock differ by an unknown offset, but
  // the offset is the same for every PDU of one sender: the least (arrival − timestamp) is the
  // quickest trip, and a PDU that arrives later than that (held in a queue, overtaken) describes
  // the entity that much earlier. Timestamps wrap every hour: the lag is taken within half an
  // hour of the floor.
  double& floor = lag_floor_[index];
  const double lag =
      floor + std::remainder(now - DisTimestampSeconds(pdu.timestamp) - floor, 3600.0);
  // A lag past the floor by more than max_jitter is taken as the sender's clock stepping.
  if (lag < floor || lag > floor + settings_.max_jitter) floor = lag;
  const double age = settings_.compensate_jitter ? lag - floor : 0.0;
  RemoteEntity& e = entities_[index];
  e.type = pdu.entity_type;
  e.marking.fill('\0');
  std::memcpy(e.marking.data(), pdu.marking.data(), pdu.marking.size());
  e.force_id = pdu.force_id;
  e.appearance = pdu.appearance;
  e.algorithm = pdu.dead_reckoning_algorithm;
  e.last_update_time = now;
  e.timestamp = pdu.timestamp;
  ++e.updates;
  ghosts_[index].Correct(now, DeadReckoningStateFromPdu(pdu), age);
  UpdateView(index, now);
  ++statistics_.accepted;
}

void DisListener::UpdateView(std::size_t index, double now) {
  const DeadReckonedPose pose = ghosts_[index].Pose(now);
  RemoteEntity& e = entities_[index];
  e.location_E = pose.location_E;
  e.position_ned = frame_.NedFromEcef(pose.location_E);
  // The station's own NED axes for every entity: over a scene a few km across the tangent planes
  // differ by ~0.009°/km, far below DIS's 3° orientation threshold.
  e.R_NS = frame_.R_EN().transpose() * pose.R_ES;
  e.attitude = ZyxEuler(e.R_NS);
  e.velocity_ned = frame_.R_EN().transpose() * pose.velocity_E;
}

void DisListener::Remove(std::size_t index) {
  entities_.erase(entities_.begin() + std::ptrdiff_t(index));
  ghosts_.erase(ghosts_.begin() + std::ptrdiff_t(index));
  lag_floor_.erase(lag_floor_.begin() + std::ptrdiff_t(index));
}

void DisListener::Refresh(double now) {
  for (std::size_t i = entities_.size(); i-- > 0;) {
    if (ghosts_[i].TimedOut(now)) {
      Remove(i);
      ++statistics_.timed_out;
    }
  }
  for (std::size_t i = 0; i < entities_.size(); ++i) UpdateView(i, now);
}

const RemoteEntity* DisListener::Find(const EntityId& id) const {
  for (const RemoteEntity& e : entities_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

const Ghost* DisListener::FindGhost(const EntityId& id) const {
  for (std::size_t i = 0; i < entities_.size(); ++i) {
    if (entities_[i].id == id) return &ghosts_[i];
  }
  return nullptr;
}

}  // namespace avalon
