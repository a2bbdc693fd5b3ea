// A fleet of remote entities as an instructor station hears it, for the tests and benchmarks of
// drawing many Ghosts: the first a DSRV, the second a submarine, then vehicles of type `rest`, on
// a level grid (NED) around a centre; and their Entity State PDUs, fed to a listener.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/geodesy.h"
#include "avalon/dis/listener.h"

namespace avalon::testing {

/// count entities, columns to a row, spacing [m] apart, centred on centre_ned [m] (NED), each
/// heading a little further round than the one before.
inline std::vector<RemoteEntity> GhostFleet(int count, int columns, double spacing,
                                            const Eigen::Vector3d& centre_ned,
                                            const EntityType& rest = EntityType{1, 4, 225}) {
  std::vector<RemoteEntity> fleet(std::size_t(count > 0 ? count : 0));
  const int rows = (count + columns - 1) / columns;
  for (int i = 0; i < count; ++i) {
    RemoteEntity& e = fleet[std::size_t(i)];
    e.id.entity = std::uint16_t(i + 1);
    e.type = i == 0 ? kDsrvEntityType : i == 1 ? kSubmarineEntityType : rest;
    std::snprintf(e.marking.data(), e.marking.size(), "G%04d", i);
    e.position_ned = centre_ned + Eigen::Vector3d(spacing * (i / columns - 0.5 * (rows - 1)),
                                                  spacing * (i % columns - 0.5 * (columns - 1)), 0);
    e.attitude.yaw = 0.01 * i;
    e.R_NS = Eigen::AngleAxisd(e.attitude.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  return fleet;
}

/// Has listener hear entity e at time [s] (the listener's clock) as an Entity State PDU, encoded
/// and decoded as on the wire: at e's position and attitude, moving at velocity_ned [m/s]
/// (DRM_FVW), relative timestamp.
inline void HearEntity(DisListener* listener, const RemoteEntity& e,
                       const Eigen::Vector3d& velocity_ned, double time) {
  static EntityStatePdu pdu;  // 4 kB of variable parameters: kept off the stack
  pdu = EntityStatePdu{};
  pdu.timestamp = DisTimestamp(time, false);
  pdu.entity_id = e.id;
  pdu.entity_type = e.type;
  pdu.dead_reckoning_algorithm = DeadReckoningAlgorithm::kFvw;
  const LocalTangentFrame& frame = listener->frame();
  pdu.location = frame.EcefFromNed(e.position_ned);
  pdu.orientation = DisEulerFromRotation(frame.R_EN() * e.R_NS);
  pdu.linear_velocity = (frame.R_EN() * velocity_ned).cast<float>();
  pdu.SetMarking(e.Marking());
  static std::array<std::uint8_t, kDisMaxPduSize> bytes;
  const std::size_t size = EncodeEntityState(pdu, bytes.data(), bytes.size());
  listener->Ingest(bytes.data(), size, time);
}

}  // namespace avalon::testing
