// DIS Entity State PDU (IEEE 1278.1-2012, "DIS 7"; the fixed part is the same in DIS 5 and 6):
// the record, its byte codec and the enumerations this project uses.
//
// The wire format is big-endian. The fixed part is 144 octets, followed by 16 octets per variable
// parameter record (docs/dis.md has the table). Decoding never throws and never allocates: a
// hostile or truncated datagram gets a DecodeStatus that says why it was refused.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "avalon/types.h"

namespace avalon {

inline constexpr std::uint16_t kDisDefaultPort = 3000;     ///< the DIS UDP port by convention
inline constexpr std::size_t kEntityStatePduSize = 144;    ///< fixed part [octets]
inline constexpr std::size_t kVariableParameterSize = 16;  ///< one variable parameter [octets]
inline constexpr std::size_t kDisMaxPduSize = 8192;        ///< MAX_PDU_SIZE_OCTETS
inline constexpr std::size_t kDisPduHeaderSize = 12;       ///< the header common to all PDUs
inline constexpr std::uint8_t kDisProtocolVersion7 = 7;    ///< IEEE 1278.1-2012
inline constexpr std::uint8_t kDisPduTypeEntityState = 1;
inline constexpr std::uint8_t kDisFamilyEntityInformation = 1;
/// Appearance bit 23 (platforms): 1 = deactivated; sent once when an entity leaves the exercise.
inline constexpr std::uint32_t kAppearanceDeactivated = 1u << 23;
/// Appearance bit 21 (platforms): 1 = frozen.
inline constexpr std::uint32_t kAppearanceFrozen = 1u << 21;

/// Dead-reckoning algorithm (DRM_xyz): F/R orientation fixed or rotating, P/V first or second
/// order in position, W/B velocity and acceleration in world (ECEF) or body axes. Any byte value
/// may arrive on the wire; values above kFvb are decoded as-is and treated as kStatic.
enum class DeadReckoningAlgorithm : std::uint8_t {
  kOther = 0,
  kStatic = 1,
  kFpw = 2,
  kRpw = 3,
  kRvw = 4,
  kFvw = 5,
  kFpb = 6,
  kRpb = 7,
  kRvb = 8,
  kFvb = 9,
};

/// Name of an algorithm ("DRM_RVW"); "unknown" for values outside the standard's list.
std::string_view ToString(DeadReckoningAlgorithm algorithm);

/// Simulation address of an entity: site and application name one node, entity one vehicle.
struct EntityId {
  std::uint16_t site = 1;
  std::uint16_t application = 1;
  std::uint16_t entity = 1;
  friend bool operator==(const EntityId& a, const EntityId& b) {
    return a.site == b.site && a.application == b.application && a.entity == b.entity;
  }
  friend bool operator!=(const EntityId& a, const EntityId& b) { return !(a == b); }
};

/// SISO-REF-010 entity type: kind.domain.country.category.subcategory.specific.extra.
struct EntityType {
  std::uint8_t kind = 1;        ///< 1 = platform
  std::uint8_t domain = 4;      ///< 4 = subsurface
  std::uint16_t country = 225;  ///< 225 = USA
  std::uint8_t category = 0;
  std::uint8_t subcategory = 0;
  std::uint8_t specific = 0;
  std::uint8_t extra = 0;
  friend bool operator==(const EntityType& a, const EntityType& b) {
    return a.kind == b.kind && a.domain == b.domain && a.country == b.country &&
           a.category == b.category && a.subcategory == b.subcategory && a.specific == b.specific &&
           a.extra == b.extra;
  }
  friend bool operator!=(const EntityType& a, const EntityType& b) { return !(a == b); }
};

/// The DSRV: platform, subsurface, USA, SSA (conventional auxiliary), DSRV (SISO-REF-010 v28).
inline constexpr EntityType kDsrvEntityType{1, 4, 225, 7, 3, 0, 0};
/// The sunken submarine: platform, subsurface, USA, SSN, class not specified.
inline constexpr EntityType kSubmarineEntityType{1, 4, 225, 3, 0, 0, 0};

/// DIS orientation: Euler angles [rad] of the entity's body axes (x forward, y right, z down)
/// relative to ECEF, rotated in the order z (psi), y' (theta), x'' (phi).
struct DisEulerAngles {
  float psi = 0;    ///< heading-like angle about ECEF z [rad]
  float theta = 0;  ///< about the once-rotated y [rad], in [-π/2, π/2]
  float phi = 0;    ///< about the body x [rad]
};

/// One variable (DIS 7) or articulation (DIS 6) parameter record, kept as raw octets.
struct VariableParameter {
  std::array<std::uint8_t, kVariableParameterSize> octets{};
};

/// Entity State PDU, field for field. Velocities and accelerations are in ECEF axes for
/// algorithms 1–5 and in body axes for 6–9; angular velocity is always in body axes.
struct EntityStatePdu {
  static constexpr int kMaxVariableParameters = 255;  ///< the count is one octet on the wire

  std::uint8_t protocol_version = kDisProtocolVersion7;  ///< 5, 6 or 7
  std::uint8_t exercise_id = 1;                          ///< 1..255
  std::uint32_t timestamp = 0;                           ///< raw DIS timestamp (see DisTimestamp)
  std::uint8_t pdu_status = 0;  ///< DIS 7 status bits; padding (0) in DIS 6
  EntityId entity_id;
  std::uint8_t force_id = 0;  ///< 0 other, 1 friendly, 2 opposing, 3 neutral
  EntityType entity_type;
  EntityType alternative_entity_type;
  Eigen::Vector3f linear_velocity = Eigen::Vector3f::Zero();  ///< [m/s]
  Vector3 location = Vector3::Zero();                         ///< ECEF (WGS84) [m]
  DisEulerAngles orientation;
  std::uint32_t appearance = 0;
  DeadReckoningAlgorithm dead_reckoning_algorithm = DeadReckoningAlgorithm::kRvw;
  std::array<std::uint8_t, 15> dead_reckoning_parameters{};       ///< "other parameters", raw
  Eigen::Vector3f linear_acceleration = Eigen::Vector3f::Zero();  ///< [m/s^2]
  Eigen::Vector3f angular_velocity = Eigen::Vector3f::Zero();     ///< body axes [rad/s]
  std::uint8_t marking_character_set = 1;                         ///< 1 = ASCII
  std::array<char, 11> marking{};  ///< NUL-padded, not NUL-terminated when full
  std::uint32_t capabilities = 0;
  int variable_parameter_count = 0;  ///< records in use, 0..kMaxVariableParameters
  std::array<VariableParameter, kMaxVariableParameters> variable_parameters{};

  /// Sets the marking from text, truncated to 11 characters and NUL-padded.
  void SetMarking(std::string_view text);
  /// The marking up to its first NUL (at most 11 characters).
  std::string_view Marking() const;
  /// Size of this PDU on the wire [octets].
  std::size_t WireSize() const {
    return kEntityStatePduSize + kVariableParameterSize * std::size_t(variable_parameter_count);
  }
};

/// Why a datagram was refused (or kOk).
enum class DecodeStatus {
  kOk,
  kTruncated,       ///< fewer octets than the header or the stated length
  kBadVersion,      ///< protocol version other than 5, 6 or 7
  kNotEntityState,  ///< PDU type is not 1 (a valid PDU of another type)
  kBadFamily,       ///< protocol family is not 1 for an Entity State PDU
  kBadLength,       ///< length field disagrees with 144 + 16 · (parameter count)
  kTooLong,         ///< length field above MAX_PDU_SIZE_OCTETS
};

/// A one-line reason for a status ("truncated: fewer octets than the PDU length says").
std::string_view ToString(DecodeStatus status);

/// The 12-octet header common to every PDU.
struct DisPduHeader {
  std::uint8_t protocol_version = 0;
  std::uint8_t exercise_id = 0;
  std::uint8_t pdu_type = 0;
  std::uint8_t protocol_family = 0;
  std::uint32_t timestamp = 0;
  std::uint16_t length = 0;  ///< of the whole PDU [octets]
};

/// Reads the common header; kTruncated if size < 12, kBadVersion if the version is not 1..7.
DecodeStatus DecodePduHeader(const std::uint8_t* data, std::size_t size, DisPduHeader* header);

/// Writes pdu at out. Returns the octets written, or 0 when capacity < pdu.WireSize() or the
/// parameter count is outside 0..255. The length field is computed, not taken from the caller.
std::size_t EncodeEntityState(const EntityStatePdu& pdu, std::uint8_t* out, std::size_t capacity);

/// Reads one Entity State PDU from the start of data (a datagram may hold more PDUs after it:
/// the header's length says where the next begins). Leaves *pdu unspecified unless kOk.
DecodeStatus DecodeEntityState(const std::uint8_t* data, std::size_t size, EntityStatePdu* pdu);

/// Checks the values a receiver is about to use: every float finite, the location within 1e9 m
/// of the Earth's centre, speeds below 1e5 m/s, accelerations below 1e5 m/s^2, angular rates
/// below 1e3 rad/s. Returns nullptr when plausible, otherwise the name of the first bad field.
const char* FindImplausibleField(const EntityStatePdu& pdu);

/// DIS timestamp of a time [s]: bits 31..1 count units of 3600/2^31 s past the hour, bit 0 is 1
/// for absolute (clocks synchronised to UTC) and 0 for relative time.
std::uint32_t DisTimestamp(double seconds, bool absolute);
/// Seconds past the hour [s] of a DIS timestamp, in [0, 3600).
double DisTimestampSeconds(std::uint32_t timestamp);

}  // namespace avalon
