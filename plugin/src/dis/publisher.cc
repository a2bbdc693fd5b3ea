#include "avalon/dis/publisher.h"

#include <cmath>

#include "avalon/error.h"

namespace avalon {
namespace {

UdpSettings SendOnly(UdpSettings udp) {
  udp.receive = false;
  return udp;
}

const DisPublisherSettings& Checked(const DisPublisherSettings& settings) {
  if (settings.exercise_id == 0) {
    throw ConfigError("dis publisher settings", 0, "exercise_id", "must be in 1..255");
  }
  return settings;
}

bool Finite(const VehicleState& s) {
  return std::isfinite(s.time) && s.position_ned.allFinite() && s.R_NS.allFinite() &&
         s.nu.allFinite();
}

bool Finite(const EntityMotion& m) {
  return m.location_E.allFinite() && m.R_ES.allFinite() && m.velocity_E.allFinite() &&
         m.acceleration_E.allFinite() && m.angular_velocity_S.allFinite();
}

}  // namespace

DisPublisher::DisPublisher(const DisPublisherSettings& settings)
    : settings_(Checked(settings)), frame_(settings.origin), socket_(SendOnly(settings.udp)) {}

int DisPublisher::AddEntity(const DisEntitySettings& settings) {
  constexpr const char* kWhere = "dis entity";
  if (settings.marking.size() > 11) {
    throw ConfigError(kWhere, 0, "marking",
                      "at most 11 characters, got \"" + settings.marking + "\"");
  }
  for (char c : settings.marking) {
    if (c < 0x20 || c > 0x7E) {
      throw ConfigError(kWhere, 0, "marking", "printable ASCII only: \"" + settings.marking + "\"");
    }
  }
  for (const Entity& e : entities_) {
    if (e.pdu.entity_id == settings.id) {
      throw ConfigError(kWhere, 0, "id",
                        "entity " + std::to_string(settings.id.site) + ":" +
                            std::to_string(settings.id.application) + ":" +
                            std::to_string(settings.id.entity) + " is already published");
    }
  }
  Entity entity(settings.player);
  EntityStatePdu& pdu = entity.pdu;
  pdu.exercise_id = settings_.exercise_id;
  pdu.entity_id = settings.id;
  pdu.force_id = settings.force_id;
  pdu.entity_type = settings.type;
  pdu.alternative_entity_type = settings.type;
  pdu.appearance = settings.appearance;
  pdu.SetMarking(settings.marking);
  pdu.dead_reckoning_algorithm = settings.player.algorithm;
  entities_.push_back(std::move(entity));
  return int(entities_.size()) - 1;
}

EntityMotion DisPublisher::MotionFromState(const VehicleState& state) const {
  EntityMotion m;
  m.location_E = frame_.EcefFromNed(state.position_ned);
  m.R_ES = frame_.R_EN() * state.R_NS;
  m.velocity_E = m.R_ES * state.nu.head<3>();
  m.angular_velocity_S = state.nu.tail<3>();
  return m;
}

UpdateReason DisPublisher::Publish(int index, const VehicleState& state) {
  if (index < 0 || std::size_t(index) >= entities_.size() || !Finite(state)) {
    ++rejected_states_;
    return UpdateReason::kNone;
  }
  Entity& entity = entities_[std::size_t(index)];
  EntityMotion motion = MotionFromState(state);
  // Acceleration over ground from successive velocities (the state carries none).
  if (entity.has_last && state.time > entity.last_time) {
    entity.acceleration_E =
        (motion.velocity_E - entity.last_velocity_E) / (state.time - entity.last_time);
  }
  entity.last_velocity_E = motion.velocity_E;
  entity.last_time = state.time;
  entity.has_last = true;
  motion.acceleration_E = entity.acceleration_E;
  return Publish(index, state.time, motion);
}

UpdateReason DisPublisher::Publish(int index, double time, const EntityMotion& motion) {
  if (index < 0 || std::size_t(index) >= entities_.size() || !std::isfinite(time) ||
      !Finite(motion)) {
    ++rejected_states_;
    return UpdateReason::kNone;
  }
  Entity& entity = entities_[std::size_t(index)];
  entity.last_motion = motion;
  const UpdateReason reason = entity.player.Check(time, motion);
  if (reason == UpdateReason::kNone) return reason;
  Send(entity, time, motion);
  return reason;
}

bool DisPublisher::Send(Entity& entity, double time, const EntityMotion& motion) {
  EntityStatePdu& pdu = entity.pdu;
  pdu.timestamp = DisTimestamp(time, settings_.absolute_timestamps);
  WriteDeadReckoningState(MakeDeadReckoningState(entity.player.settings().algorithm, motion), &pdu);
  last_size_ = EncodeEntityState(pdu, buffer_.data(), buffer_.size());
  // The Player's Ghost copy restarts from what receivers will decode (float-rounded values).
  entity.player.Sent(time, DeadReckoningStateFromPdu(pdu));
  const bool sent = socket_.Send(buffer_.data(), last_size_);
  if (sent) ++pdus_sent_;
  return sent;
}

void DisPublisher::SetAppearance(int index, std::uint32_t appearance) {
  if (index < 0 || std::size_t(index) >= entities_.size()) return;
  Entity& entity = entities_[std::size_t(index)];
  if (entity.pdu.appearance != appearance) {
    entity.pdu.appearance = appearance;
    entity.player.ForceUpdate();
  }
}

bool DisPublisher::Deactivate(int index, double time) {
  if (index < 0 || std::size_t(index) >= entities_.size() || !std::isfinite(time)) return false;
  Entity& entity = entities_[std::size_t(index)];
  entity.pdu.appearance |= kAppearanceDeactivated;
  return Send(entity, time, entity.last_motion);
}

}  // namespace avalon
