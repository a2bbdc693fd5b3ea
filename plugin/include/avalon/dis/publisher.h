// DisPublisher: the Player side of DIS for a simulation that knows its vehicles' VehicleState.
//
// Typical use (the demo's --dis-send):
//   avalon::DisPublisherSettings settings;
//   settings.origin = {36.6, -121.9, 0};           // the scene's NED origin on the Earth
//   avalon::DisPublisher publisher(settings);       // broadcast to port 3000 by default
//   avalon::DisEntitySettings dsrv;
//   dsrv.id = {1, 1, 1};
//   dsrv.marking = "DSRV-1";
//   const int handle = publisher.AddEntity(dsrv);
//   // every frame:
//   publisher.Publish(handle, action.state());      // sends only when thresholds or heartbeat say
//   // on exit:
//   publisher.Deactivate(handle, time);
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/geodesy.h"
#include "avalon/dis/player_ghost.h"
#include "avalon/dis/udp_transport.h"
#include "avalon/vehicle_state.h"

namespace avalon {

/// One published entity.
struct DisEntitySettings {
  EntityId id;  ///< unique in the exercise
  EntityType type = kDsrvEntityType;
  std::string marking = "DSRV-1";  ///< ASCII, at most 11 characters
  std::uint8_t force_id = 1;       ///< 1 = friendly
  std::uint32_t appearance = 0;    ///< 0 = plain, active
  PlayerSettings player;           ///< thresholds, heartbeat, algorithm
};

struct DisPublisherSettings {
  std::uint8_t exercise_id = 1;      ///< 1..255
  GeodeticOrigin origin;             ///< of the scene's NED frame
  UdpSettings udp;                   ///< where to send (its receive flag is ignored)
  bool absolute_timestamps = false;  ///< set only when this host's clock is UTC-synchronised
};

class DisPublisher {
 public:
  /// Throws ConfigError for bad settings (exercise_id 0, bad origin, bad addresses) and
  /// std::system_error when the socket cannot be opened.
  explicit DisPublisher(const DisPublisherSettings& settings);

  /// Registers an entity and returns its handle. Throws ConfigError (file "dis entity", the field)
  /// for a marking longer than 11 characters or not printable ASCII, a duplicate id, or bad
  /// player settings. Call before the simulation loop: this allocates.
  int AddEntity(const DisEntitySettings& settings);

  /// Called every frame with the vehicle's state (time is VehicleState::time [s]). Sends an
  /// Entity State PDU when the Player asks (first call, threshold, heartbeat, forced) and returns
  /// why, or kNone. A state with non-finite values is not sent (counted in rejected_states).
  /// Never throws, never allocates. Acceleration is the difference of successive velocities.
  UpdateReason Publish(int entity, const VehicleState& state);
  /// The same from motion already in ECEF.
  UpdateReason Publish(int entity, double time, const EntityMotion& motion);

  /// Changes the appearance (e.g. kAppearanceFrozen); the next Publish sends it.
  void SetAppearance(int entity, std::uint32_t appearance);
  /// Sends a final PDU with the deactivated bit set, at the last published pose; receivers drop
  /// the entity. Returns false if it could not be sent. Never throws.
  bool Deactivate(int entity, double time);

  /// The motion in ECEF of a VehicleState (location of O, body axes, velocities).
  EntityMotion MotionFromState(const VehicleState& state) const;

  const LocalTangentFrame& frame() const { return frame_; }
  const Player& player(int entity) const { return entities_.at(std::size_t(entity)).player; }
  /// The last PDU this publisher encoded, exactly as sent (for logs, captures and tests).
  const std::uint8_t* last_pdu() const { return buffer_.data(); }
  std::size_t last_pdu_size() const { return last_size_; }
  std::uint64_t pdus_sent() const { return pdus_sent_; }
  std::uint64_t send_failures() const { return socket_.send_failures(); }
  std::uint64_t rejected_states() const { return rejected_states_; }

 private:
  struct Entity {
    explicit Entity(const PlayerSettings& player_settings) : player(player_settings) {}
    EntityStatePdu pdu;  // identity fields filled once; kinematics written per send
    Player player;
    Vector3 last_velocity_E = Vector3::Zero();
    double last_time = 0;
    bool has_last = false;
    Vector3 acceleration_E = Vector3::Zero();
    EntityMotion last_motion;
  };
  bool Send(Entity& entity, double time, const EntityMotion& motion);

  DisPublisherSettings settings_;
  LocalTangentFrame frame_;
  UdpSocket socket_;
  std::vector<Entity> entities_;
  std::array<std::uint8_t, kDisMaxPduSize> buffer_{};
  std::size_t last_size_ = 0;
  std::uint64_t pdus_sent_ = 0;
  std::uint64_t rejected_states_ = 0;
};

}  // namespace avalon
