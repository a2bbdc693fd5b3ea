#include "avalon/dis/entity_state_pdu.h"

#include <cmath>
#include <cstring>

namespace avalon {
namespace {

// Big-endian writers and readers over a cursor. Callers check the size before they start, so
// these never bounds-check individually.
class Writer {
 public:
  explicit Writer(std::uint8_t* out) : out_(out) {}
  void U8(std::uint8_t v) { *out_++ = v; }
  void U16(std::uint16_t v) {
    U8(std::uint8_t(v >> 8));
    U8(std::uint8_t(v));
  }
  void U32(std::uint32_t v) {
    U16(std::uint16_t(v >> 16));
    U16(std::uint16_t(v));
  }
  void U64(std::uint64_t v) {
    U32(std::uint32_t(v >> 32));
    U32(std::uint32_t(v));
  }
  void F32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    U32(bits);
  }
  void F64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    U64(bits);
  }
  void Bytes(const std::uint8_t* data, std::size_t n) {
    std::memcpy(out_, data, n);
    out_ += n;
  }
  void Type(const EntityType& t) {
    U8(t.kind);
    U8(t.domain);
    U16(t.country);
    U8(t.category);
    U8(t.subcategory);
    U8(t.specific);
    U8(t.extra);
  }
  void Vec3f(const Eigen::Vector3f& v) {
    F32(v.x());
    F32(v.y());
    F32(v.z());
  }

 private:
  std::uint8_t* out_;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* in) : in_(in) {}
  std::uint8_t U8() { return *in_++; }
  std::uint16_t U16() {
    std::uint16_t hi = U8();
    return std::uint16_t((hi << 8) | U8());
  }
  std::uint32_t U32() {
    std::uint32_t hi = U16();
    return (hi << 16) | U16();
  }
  std::uint64_t U64() {
    std::uint64_t hi = U32();
    return (hi << 32) | U32();
  }
  float F32() {
    std::uint32_t bits = U32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  double F64() {
    std::uint64_t bits = U64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  void Bytes(std::uint8_t* data, std::size_t n) {
    std::memcpy(data, in_, n);
    in_ += n;
  }
  EntityType Type() {
    EntityType t;
    t.kind = U8();
    t.domain = U8();
    t.country = U16();
    t.category = U8();
    t.subcategory = U8();
    t.specific = U8();
    t.extra = U8();
    return t;
  }
  Eigen::Vector3f Vec3f() {
    float x = F32();
    float y = F32();
    float z = F32();
    return {x, y, z};
  }

 private:
  const std::uint8_t* in_;
};

bool Finite(const Eigen::Vector3f& v) { return v.allFinite(); }

}  // namespace

std::string_view ToString(DeadReckoningAlgorithm algorithm) {
  switch (algorithm) {
    case DeadReckoningAlgorithm::kOther:
      return "DRM_Other";
    case DeadReckoningAlgorithm::kStatic:
      return "DRM_Static";
    case DeadReckoningAlgorithm::kFpw:
      return "DRM_FPW";
    case DeadReckoningAlgorithm::kRpw:
      return "DRM_RPW";
    case DeadReckoningAlgorithm::kRvw:
      return "DRM_RVW";
    case DeadReckoningAlgorithm::kFvw:
      return "DRM_FVW";
    case DeadReckoningAlgorithm::kFpb:
      return "DRM_FPB";
    case DeadReckoningAlgorithm::kRpb:
      return "DRM_RPB";
    case DeadReckoningAlgorithm::kRvb:
      return "DRM_RVB";
    case DeadReckoningAlgorithm::kFvb:
      return "DRM_FVB";
  }
  return "unknown";
}

std::string_view ToString(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kTruncated:
      return "truncated: fewer octets than the PDU needs";
    case DecodeStatus::kBadVersion:
      return "protocol version: not a DIS version this reads";
    case DecodeStatus::kNotEntityState:
      return "PDU type: not an Entity State PDU";
    case DecodeStatus::kBadFamily:
      return "protocol family: not Entity Information";
    case DecodeStatus::kBadLength:
      return "PDU length: disagrees with the parameter count";
    case DecodeStatus::kTooLong:
      return "PDU length: above MAX_PDU_SIZE_OCTETS";
  }
  return "unknown status";
}

void EntityStatePdu::SetMarking(std::string_view text) {
  marking.fill('\0');
  std::size_t n = text.size() < marking.size() ? text.size() : marking.size();
  std::memcpy(marking.data(), text.data(), n);
}

std::string_view EntityStatePdu::Marking() const {
  std::size_t n = 0;
  while (n < marking.size() && marking[n] != '\0') ++n;
  return {marking.data(), n};
}

DecodeStatus DecodePduHeader(const std::uint8_t* data, std::size_t size, DisPduHeader* header) {
  if (data == nullptr || size < kDisPduHeaderSize) return DecodeStatus::kTruncated;
  Reader r(data);
  header->protocol_version = r.U8();
  header->exercise_id = r.U8();
  header->pdu_type = r.U8();
  header->protocol_family = r.U8();
  header->timestamp = r.U32();
  header->length = r.U16();
  if (header->protocol_version < 1 || header->protocol_version > 7) {
    return DecodeStatus::kBadVersion;
  }
  return DecodeStatus::kOk;
}

std::size_t EncodeEntityState(const EntityStatePdu& pdu, std::uint8_t* out, std::size_t capacity) {
  if (pdu.variable_parameter_count < 0 ||
      pdu.variable_parameter_count > EntityStatePdu::kMaxVariableParameters) {
    return 0;
  }
  const std::size_t size = pdu.WireSize();
  if (out == nullptr || capacity < size) return 0;

  // Layout: IEEE 1278.1-2012 §7.2.2 (docs/dis.md reproduces the table with offsets).
  Writer w(out);
  w.U8(pdu.protocol_version);
  w.U8(pdu.exercise_id);
  w.U8(kDisPduTypeEntityState);
  w.U8(kDisFamilyEntityInformation);
  w.U32(pdu.timestamp);
  w.U16(std::uint16_t(size));
  w.U8(pdu.protocol_version >= 7 ? pdu.pdu_status : 0);
  w.U8(0);
  w.U16(pdu.entity_id.site);
  w.U16(pdu.entity_id.application);
  w.U16(pdu.entity_id.entity);
  w.U8(pdu.force_id);
  w.U8(std::uint8_t(pdu.variable_parameter_count));
  w.Type(pdu.entity_type);
  w.Type(pdu.alternative_entity_type);
  w.Vec3f(pdu.linear_velocity);
  w.F64(pdu.location.x());
  w.F64(pdu.location.y());
  w.F64(pdu.location.z());
  w.F32(pdu.orientation.psi);
  w.F32(pdu.orientation.theta);
  w.F32(pdu.orientation.phi);
  w.U32(pdu.appearance);
  w.U8(std::uint8_t(pdu.dead_reckoning_algorithm));
  w.Bytes(pdu.dead_reckoning_parameters.data(), pdu.dead_reckoning_parameters.size());
  w.Vec3f(pdu.linear_acceleration);
  w.Vec3f(pdu.angular_velocity);
  w.U8(pdu.marking_character_set);
  w.Bytes(reinterpret_cast<const std::uint8_t*>(pdu.marking.data()), pdu.marking.size());
  w.U32(pdu.capabilities);
  for (int i = 0; i < pdu.variable_parameter_count; ++i) {
    w.Bytes(pdu.variable_parameters[std::size_t(i)].octets.data(), kVariableParameterSize);
  }
  return size;
}

DecodeStatus DecodeEntityState(const std::uint8_t* data, std::size_t size, EntityStatePdu* pdu) {
  DisPduHeader header;
  if (DecodeStatus s = DecodePduHeader(data, size, &header); s != DecodeStatus::kOk) return s;
  if (header.protocol_version < 5) return DecodeStatus::kBadVersion;
  if (header.pdu_type != kDisPduTypeEntityState) return DecodeStatus::kNotEntityState;
  if (header.protocol_family != kDisFamilyEntityInformation) return DecodeStatus::kBadFamily;
  if (header.length > kDisMaxPduSize) return DecodeStatus::kTooLong;
  if (size < kEntityStatePduSize || size < header.length) return DecodeStatus::kTruncated;
  const std::uint8_t count = data[19];
  if (header.length != kEntityStatePduSize + kVariableParameterSize * count) {
    return DecodeStatus::kBadLength;
  }

  Reader r(data + 10);  // after the length field: status, padding, then the body
  pdu->protocol_version = header.protocol_version;
  pdu->exercise_id = header.exercise_id;
  pdu->timestamp = header.timestamp;
  pdu->pdu_status = r.U8();
  if (header.protocol_version < 7) pdu->pdu_status = 0;  // DIS 5/6: padding
  r.U8();
  pdu->entity_id.site = r.U16();
  pdu->entity_id.application = r.U16();
  pdu->entity_id.entity = r.U16();
  pdu->force_id = r.U8();
  pdu->variable_parameter_count = r.U8();
  pdu->entity_type = r.Type();
  pdu->alternative_entity_type = r.Type();
  pdu->linear_velocity = r.Vec3f();
  const double x = r.F64();
  const double y = r.F64();
  const double z = r.F64();
  pdu->location = {x, y, z};
  pdu->orientation.psi = r.F32();
  pdu->orientation.theta = r.F32();
  pdu->orientation.phi = r.F32();
  pdu->appearance = r.U32();
  pdu->dead_reckoning_algorithm = DeadReckoningAlgorithm(r.U8());
  r.Bytes(pdu->dead_reckoning_parameters.data(), pdu->dead_reckoning_parameters.size());
  pdu->linear_acceleration = r.Vec3f();
  pdu->angular_velocity = r.Vec3f();
  pdu->marking_character_set = r.U8();
  r.Bytes(reinterpret_cast<std::uint8_t*>(pdu->marking.data()), pdu->marking.size());
  pdu->capabilities = r.U32();
  for (int i = 0; i < pdu->variable_parameter_count; ++i) {
    r.Bytes(pdu->variable_parameters[std::size_t(i)].octets.data(), kVariableParameterSize);
  }
  return DecodeStatus::kOk;
}

const char* FindImplausibleField(const EntityStatePdu& pdu) {
  // Bounds far beyond any vehicle (geostationary orbit is 4.2e7 m from the centre), chosen so
  // that squaring or integrating them for a minute stays finite in double.
  constexpr double kMaxRadius = 1e9;
  constexpr float kMaxSpeed = 1e5f;
  constexpr float kMaxAcceleration = 1e5f;
  constexpr float kMaxAngularRate = 1e3f;
  if (!pdu.location.allFinite() || pdu.location.norm() > kMaxRadius) return "location";
  if (!Finite(pdu.linear_velocity) || pdu.linear_velocity.norm() > kMaxSpeed) {
    return "linear velocity";
  }
  if (!std::isfinite(pdu.orientation.psi) || !std::isfinite(pdu.orientation.theta) ||
      !std::isfinite(pdu.orientation.phi) || std::fabs(pdu.orientation.psi) > 100.0f ||
      std::fabs(pdu.orientation.theta) > 100.0f || std::fabs(pdu.orientation.phi) > 100.0f) {
    return "orientation";
  }
  if (!Finite(pdu.linear_acceleration) || pdu.linear_acceleration.norm() > kMaxAcceleration) {
    return "linear acceleration";
  }
  if (!Finite(pdu.angular_velocity) || pdu.angular_velocity.norm() > kMaxAngularRate) {
    return "angular velocity";
  }
  return nullptr;
}

std::uint32_t DisTimestamp(double seconds, bool absolute) {
  // IEEE 1278.1 §6.2.88: 2^31 units per hour in bits 31..1.
  constexpr double kUnitsPerSecond = 2147483648.0 / 3600.0;
  double past_hour = std::isfinite(seconds) ? std::fmod(seconds, 3600.0) : 0.0;
  if (past_hour < 0) past_hour += 3600.0;
  std::uint64_t units = std::uint64_t(past_hour * kUnitsPerSecond);
  if (units > 0x7FFFFFFFu) units = 0x7FFFFFFFu;
  return (std::uint32_t(units) << 1) | (absolute ? 1u : 0u);
}

double DisTimestampSeconds(std::uint32_t timestamp) {
  return double(timestamp >> 1) * (3600.0 / 2147483648.0);
}

}  // namespace avalon
