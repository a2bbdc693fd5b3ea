// DisListener: the Ghost side of DIS, for an instructor station or any node that draws others.
//
// Typical use (the demo's --dis-view):
//   avalon::DisListenerSettings settings;
//   settings.origin = {36.6, -121.9, 0};            // this station's NED origin
//   avalon::DisListener listener(settings);          // port 3000 on every interface
//   // every frame, with a steady clock in seconds:
//   listener.Poll(now);                              // drains the socket; never waits
//   for (const avalon::RemoteEntity& e : listener.entities()) Draw(e.position_ned, e.R_NS);
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/geodesy.h"
#include "avalon/dis/player_ghost.h"
#include "avalon/dis/udp_transport.h"
#include "avalon/frames.h"

namespace avalon {

struct DisListenerSettings {
  std::uint8_t exercise_id = 1;  ///< PDUs of other exercises are ignored
  GeodeticOrigin origin;         ///< of this station's NED frame
  UdpSettings udp;               ///< where to listen (its destination is not used)
  GhostSettings ghost;           ///< timeout and blending
  /// Ghosts kept; updates for more are counted and dropped. The default holds a fleet of a
  /// thousand vehicles (docs/dis.md) twice over.
  int max_entities = 2048;
  int max_datagrams_per_poll = 1024;  ///< bounds the work of one Poll under a flood
  /// Ignore PDUs from this site and application (this node's own publisher), when set.
  bool ignore_own = false;
  std::uint16_t own_site = 0;
  std::uint16_t own_application = 0;
  /// Dead-reckon a PDU that took longer on the way than its sender's quickest from its timestamp,
  /// up to max_jitter [s] (docs/dis.md, "Network faults"). This assumes the sender's clock runs
  /// at the rate of this station's (DIS is real time); turn it off for a sender that does not.
  bool compensate_jitter = true;
  double max_jitter = 2.0;
  /// When not empty, only PDUs whose entity ID names one of these sites are applied; the rest
  /// (another site's traffic, or IDs spoofed to look like it) are counted in other_site.
  std::vector<std::uint16_t> accepted_sites;
};

/// A remote entity as this station shows it, at the time of the last Poll or Refresh.
struct RemoteEntity {
  EntityId id;
  EntityType type;
  std::array<char, 12> marking{};  ///< NUL-terminated
  std::uint8_t force_id = 0;
  std::uint32_t appearance = 0;
  DeadReckoningAlgorithm algorithm = DeadReckoningAlgorithm::kStatic;
  double last_update_time = 0;             ///< when its last PDU arrived [s], the caller's clock
  std::uint32_t timestamp = 0;             ///< raw DIS timestamp of that PDU (the sender's clock)
  std::uint64_t updates = 0;               ///< PDUs accepted for it
  Vector3 position_ned = Vector3::Zero();  ///< body origin [m] in this station's NED frame
  Matrix3 R_NS = Matrix3::Identity();      ///< body axes (x fwd, y stbd, z down) in NED
  EulerAngles attitude;                    ///< φ θ ψ [rad] of R_NS
  Vector3 velocity_ned = Vector3::Zero();  ///< [m/s]
  Vector3 location_E = Vector3::Zero();    ///< the same position in ECEF [m]

  std::string_view Marking() const { return marking.data(); }
};

class DisListener {
 public:
  struct Statistics {
    std::uint64_t datagrams = 0;       ///< received
    std::uint64_t accepted = 0;        ///< Entity State PDUs applied to a Ghost
    std::uint64_t malformed = 0;       ///< refused by the decoder (truncated, bad length, ...)
    std::uint64_t implausible = 0;     ///< decoded, but non-finite or absurd values
    std::uint64_t other_exercise = 0;  ///< exercise ID filter
    std::uint64_t other_site = 0;      ///< site filter (accepted_sites)
    std::uint64_t stale = 0;  ///< duplicated, or older than the entity's last PDU (reordered)
    std::uint64_t other_pdu_types = 0;  ///< valid PDUs that are not Entity State
    std::uint64_t own = 0;              ///< from this node's own site and application
    std::uint64_t over_capacity = 0;    ///< new entities beyond max_entities
    std::uint64_t timed_out = 0;        ///< Ghosts dropped for silence
    std::uint64_t deactivated = 0;      ///< Ghosts dropped on a deactivated PDU
    /// Polls that stopped at max_datagrams_per_poll: datagrams were left waiting, and under a
    /// sustained flood the kernel drops what overflows the socket's receive buffer.
    std::uint64_t poll_limit_hits = 0;
  };

  /// Throws ConfigError for bad settings and std::system_error when the socket cannot be opened.
  explicit DisListener(const DisListenerSettings& settings);
  /// A listener without a socket, fed through Ingest (tests, replays, fuzzing).
  static DisListener WithoutSocket(const DisListenerSettings& settings);

  /// Reads every pending datagram (at most max_datagrams_per_poll), then Refresh(now). now is
  /// this station's clock [s], the same clock for every call. Never waits, throws or allocates.
  void Poll(double now);
  /// Applies one datagram (which may bundle several PDUs) received at now [s]. An Entity State
  /// PDU whose timestamp is not newer than the last one applied to its entity (a duplicate, or
  /// one overtaken on the way) is not applied, and one that took longer on the way than the
  /// entity's quickest is dead-reckoned from its timestamp, so a Ghost never goes back in time
  /// (docs/dis.md, "Network faults").
  void Ingest(const std::uint8_t* data, std::size_t size, double now);
  /// Drops timed-out Ghosts and recomputes every entity's displayed pose at now [s].
  void Refresh(double now);

  const std::vector<RemoteEntity>& entities() const { return entities_; }
  /// The entity with this id, or nullptr.
  const RemoteEntity* Find(const EntityId& id) const;
  /// Its Ghost (for the raw dead-reckoned track), or nullptr.
  const Ghost* FindGhost(const EntityId& id) const;
  /// The Ghost of entities()[index] (no search: a station drawing every entity each frame takes
  /// them in order). index < entities().size().
  const Ghost& ghost(std::size_t index) const { return ghosts_[index]; }
  const Statistics& statistics() const { return statistics_; }
  /// The port the socket is bound to (0 without a socket).
  std::uint16_t local_port() const;
  const LocalTangentFrame& frame() const { return frame_; }

 private:
  struct NoSocket {};
  DisListener(const DisListenerSettings& settings, NoSocket);
  void Apply(const EntityStatePdu& pdu, double now);
  void UpdateView(std::size_t index, double now);
  void Remove(std::size_t index);

  DisListenerSettings settings_;
  LocalTangentFrame frame_;
  std::vector<UdpSocket> socket_;  // zero or one
  std::vector<RemoteEntity> entities_;
  std::vector<Ghost> ghosts_;  // parallel to entities_
  // Parallel to entities_: the least (arrival − timestamp) seen [s], the sender's clock offset
  // plus the quickest latency; a PDU that arrives later than that is that much older.
  std::vector<double> lag_floor_;
  std::array<std::uint8_t, kDisMaxPduSize + 1> buffer_{};
  EntityStatePdu pdu_;  // decode target, reused
  Statistics statistics_;
};

}  // namespace avalon
