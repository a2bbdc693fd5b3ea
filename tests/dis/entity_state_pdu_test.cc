#include "avalon/dis/entity_state_pdu.h"

#include <array>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "dis/dis_test_util.h"

namespace avalon {
namespace {

using test::FromHex;
using test::kGoldenEspduHex;

void ExpectSamePdu(const EntityStatePdu& a, const EntityStatePdu& b) {
  EXPECT_EQ(a.protocol_version, b.protocol_version);
  EXPECT_EQ(a.exercise_id, b.exercise_id);
  EXPECT_EQ(a.timestamp, b.timestamp);
  EXPECT_EQ(a.pdu_status, b.pdu_status);
  EXPECT_EQ(a.entity_id, b.entity_id);
  EXPECT_EQ(a.force_id, b.force_id);
  EXPECT_EQ(a.entity_type, b.entity_type);
  EXPECT_EQ(a.alternative_entity_type, b.alternative_entity_type);
  // Floats and doubles travel bit for bit.
  EXPECT_EQ(a.linear_velocity, b.linear_velocity);
  EXPECT_EQ(a.location, b.location);
  EXPECT_EQ(a.orientation.psi, b.orientation.psi);
  EXPECT_EQ(a.orientation.theta, b.orientation.theta);
  EXPECT_EQ(a.orientation.phi, b.orientation.phi);
  EXPECT_EQ(a.appearance, b.appearance);
  EXPECT_EQ(a.dead_reckoning_algorithm, b.dead_reckoning_algorithm);
  EXPECT_EQ(a.dead_reckoning_parameters, b.dead_reckoning_parameters);
  EXPECT_EQ(a.linear_acceleration, b.linear_acceleration);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.marking_character_set, b.marking_character_set);
  EXPECT_EQ(a.marking, b.marking);
  EXPECT_EQ(a.capabilities, b.capabilities);
  ASSERT_EQ(a.variable_parameter_count, b.variable_parameter_count);
  for (int i = 0; i < a.variable_parameter_count; ++i) {
    EXPECT_EQ(a.variable_parameters[std::size_t(i)].octets,
              b.variable_parameters[std::size_t(i)].octets);
  }
}

// The published worked example, field by field (values from the reference's hand encoder).
EntityStatePdu GoldenPdu() {
  EntityStatePdu p;
  p.protocol_version = 7;
  p.exercise_id = 1;
  p.timestamp = 0x80000001u;
  p.entity_id = {1, 2, 3};
  p.force_id = 1;
  p.entity_type = kDsrvEntityType;
  p.alternative_entity_type = kDsrvEntityType;
  p.linear_velocity = {1.5f, -0.25f, 0.125f};
  p.location = {-2707064.123, -4260174.5, 3885327.75};
  p.orientation = {0.5f, -0.125f, 0.0625f};
  p.dead_reckoning_algorithm = DeadReckoningAlgorithm::kRvw;
  p.linear_acceleration = {0.01f, 0.02f, 0.03f};
  p.angular_velocity = {0.001f, 0.002f, 0.003f};
  p.SetMarking("DSRV-1");
  return p;
}

TEST(EntityStatePdu, EncodesThePublishedExampleByteForByte) {
  const std::vector<std::uint8_t> golden = FromHex(kGoldenEspduHex);
  ASSERT_EQ(golden.size(), kEntityStatePduSize);
  std::array<std::uint8_t, kEntityStatePduSize> out{};
  ASSERT_EQ(EncodeEntityState(GoldenPdu(), out.data(), out.size()), kEntityStatePduSize);
  EXPECT_EQ(test::ToHex(out.data(), out.size()), test::ToHex(golden.data(), golden.size()));
}

TEST(EntityStatePdu, DecodesThePublishedExampleFieldByField) {
  const std::vector<std::uint8_t> golden = FromHex(kGoldenEspduHex);
  EntityStatePdu p;
  ASSERT_EQ(DecodeEntityState(golden.data(), golden.size(), &p), DecodeStatus::kOk);
  ExpectSamePdu(p, GoldenPdu());
  EXPECT_EQ(p.Marking(), "DSRV-1");
  EXPECT_EQ(p.entity_type, kDsrvEntityType);
}

TEST(EntityStatePdu, RoundTripsEveryFieldOfRandomPdus) {
  std::mt19937 rng(1278);
  for (int trial = 0; trial < 200; ++trial) {
    const int parameters = trial % 5 == 0 ? trial % 17 : 0;
    const EntityStatePdu in = test::RandomPdu(rng, parameters);
    std::vector<std::uint8_t> bytes(in.WireSize());
    ASSERT_EQ(EncodeEntityState(in, bytes.data(), bytes.size()), bytes.size());
    EXPECT_EQ(bytes[8] << 8 | bytes[9], int(bytes.size())) << "length field";
    EntityStatePdu out;
    ASSERT_EQ(DecodeEntityState(bytes.data(), bytes.size(), &out), DecodeStatus::kOk);
    ExpectSamePdu(out, in);
  }
}

TEST(EntityStatePdu, RoundTripsTheLargestParameterCount) {
  std::mt19937 rng(7);
  const EntityStatePdu in = test::RandomPdu(rng, EntityStatePdu::kMaxVariableParameters);
  std::vector<std::uint8_t> bytes(in.WireSize());
  ASSERT_EQ(EncodeEntityState(in, bytes.data(), bytes.size()), 144u + 16u * 255u);
  EntityStatePdu out;
  ASSERT_EQ(DecodeEntityState(bytes.data(), bytes.size(), &out), DecodeStatus::kOk);
  ExpectSamePdu(out, in);
}

TEST(EntityStatePdu, EncodeRefusesASmallBufferAndABadCount) {
  EntityStatePdu p = GoldenPdu();
  std::array<std::uint8_t, kEntityStatePduSize - 1> small{};
  EXPECT_EQ(EncodeEntityState(p, small.data(), small.size()), 0u);
  p.variable_parameter_count = 256;
  std::vector<std::uint8_t> big(kDisMaxPduSize);
  EXPECT_EQ(EncodeEntityState(p, big.data(), big.size()), 0u);
  p.variable_parameter_count = -1;
  EXPECT_EQ(EncodeEntityState(p, big.data(), big.size()), 0u);
}

TEST(EntityStatePdu, DecodeRejectsEveryTruncation) {
  const std::vector<std::uint8_t> golden = FromHex(kGoldenEspduHex);
  EntityStatePdu p;
  for (std::size_t n = 0; n < golden.size(); ++n) {
    EXPECT_EQ(DecodeEntityState(golden.data(), n, &p), DecodeStatus::kTruncated) << n;
  }
  EXPECT_EQ(DecodeEntityState(nullptr, 144, &p), DecodeStatus::kTruncated);
}

TEST(EntityStatePdu, DecodeNamesWhatIsWrongWithTheHeader) {
  const std::vector<std::uint8_t> golden = FromHex(kGoldenEspduHex);
  EntityStatePdu p;
  auto with = [&](std::size_t offset, std::uint8_t value) {
    std::vector<std::uint8_t> b = golden;
    b[offset] = value;
    return DecodeEntityState(b.data(), b.size(), &p);
  };
  EXPECT_EQ(with(0, 0), DecodeStatus::kBadVersion);
  EXPECT_EQ(with(0, 4), DecodeStatus::kBadVersion);
  EXPECT_EQ(with(0, 8), DecodeStatus::kBadVersion);
  EXPECT_EQ(with(2, 2), DecodeStatus::kNotEntityState);
  EXPECT_EQ(with(3, 2), DecodeStatus::kBadFamily);
  EXPECT_EQ(with(19, 1), DecodeStatus::kBadLength);    // one parameter claimed, none present
  EXPECT_EQ(with(9, 0x91), DecodeStatus::kTruncated);  // length 145 > 144 octets given
  EXPECT_EQ(with(8, 0xFF), DecodeStatus::kTooLong);
  EXPECT_EQ(with(0, 6), DecodeStatus::kOk);  // DIS 6 has the same layout
  EXPECT_EQ(with(0, 5), DecodeStatus::kOk);
  EXPECT_FALSE(ToString(DecodeStatus::kBadLength).empty());
}

TEST(EntityStatePdu, DisSixReadsStatusOctetAsPadding) {
  std::vector<std::uint8_t> b = FromHex(kGoldenEspduHex);
  b[0] = 6;
  b[10] = 0x5A;
  EntityStatePdu p;
  ASSERT_EQ(DecodeEntityState(b.data(), b.size(), &p), DecodeStatus::kOk);
  EXPECT_EQ(p.pdu_status, 0);
  b[0] = 7;
  ASSERT_EQ(DecodeEntityState(b.data(), b.size(), &p), DecodeStatus::kOk);
  EXPECT_EQ(p.pdu_status, 0x5A);
}

TEST(EntityStatePdu, MarkingIsTruncatedToElevenCharacters) {
  EntityStatePdu p;
  p.SetMarking("SUBMARINE-12345");
  EXPECT_EQ(p.Marking(), "SUBMARINE-1");
  p.SetMarking("");
  EXPECT_EQ(p.Marking(), "");
}

TEST(EntityStatePdu, PlausibilityCheckNamesTheBadField) {
  EntityStatePdu p = GoldenPdu();
  EXPECT_EQ(FindImplausibleField(p), nullptr);
  p.location.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(FindImplausibleField(p), "location");
  p = GoldenPdu();
  p.location = {2e9, 0, 0};
  EXPECT_STREQ(FindImplausibleField(p), "location");
  p = GoldenPdu();
  p.linear_velocity.y() = std::numeric_limits<float>::infinity();
  EXPECT_STREQ(FindImplausibleField(p), "linear velocity");
  p = GoldenPdu();
  p.orientation.theta = std::numeric_limits<float>::quiet_NaN();
  EXPECT_STREQ(FindImplausibleField(p), "orientation");
  p = GoldenPdu();
  p.linear_acceleration.z() = 1e30f;
  EXPECT_STREQ(FindImplausibleField(p), "linear acceleration");
  p = GoldenPdu();
  p.angular_velocity.x() = -1e30f;
  EXPECT_STREQ(FindImplausibleField(p), "angular velocity");
}

TEST(DisTimestamp, CountsUnitsOfTheHourAndFlagsAbsoluteTime) {
  // 1800 s is half an hour: 2^30 units, shifted left by one.
  EXPECT_EQ(DisTimestamp(1800.0, false), 0x80000000u);
  EXPECT_EQ(DisTimestamp(1800.0, true), 0x80000001u);
  EXPECT_EQ(DisTimestamp(0.0, false), 0u);
  EXPECT_EQ(DisTimestamp(3600.0 + 1800.0, false), 0x80000000u) << "wraps each hour";
  EXPECT_NEAR(DisTimestampSeconds(DisTimestamp(1234.5678, false)), 1234.5678, 2e-6);
  EXPECT_EQ(DisTimestamp(std::numeric_limits<double>::quiet_NaN(), false), 0u);
}

}  // namespace
}  // namespace avalon
