// Interoperability with independent DIS implementations: open-dis (npm, open-dis-javascript)
// decodes our PDUs and encodes PDUs we decode, and Wireshark's DIS dissector (tshark) reads a
// capture of our traffic. Skipped only when node or tshark is not installed.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/publisher.h"
#include "dis/dis_test_util.h"

namespace avalon {
namespace {

using Fields = std::map<std::string, std::string>;

const std::string kNode = AVALON_NODE_EXECUTABLE;
const std::string kTshark = AVALON_TSHARK_EXECUTABLE;
const std::string kNodeModules = AVALON_OPEN_DIS_MODULES;
const std::string kScripts = std::string(AVALON_SOURCE_DIR) + "/tests/dis/interop";

std::string Number(double v) {
  char s[64];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

std::string Hex(const std::uint8_t* data, std::size_t n) { return test::ToHex(data, n); }

// A variable parameter record as open-dis reads it: u8, f64, u32, u16, u8 (big-endian).
VariableParameter MakeParameter(std::uint8_t type, double f64, std::uint32_t u32, std::uint16_t u16,
                                std::uint8_t u8) {
  VariableParameter p;
  p.octets[0] = type;
  std::uint64_t bits;
  std::memcpy(&bits, &f64, sizeof bits);
  for (int i = 0; i < 8; ++i) p.octets[std::size_t(1 + i)] = std::uint8_t(bits >> (56 - 8 * i));
  for (int i = 0; i < 4; ++i) p.octets[std::size_t(9 + i)] = std::uint8_t(u32 >> (24 - 8 * i));
  p.octets[13] = std::uint8_t(u16 >> 8);
  p.octets[14] = std::uint8_t(u16);
  p.octets[15] = u8;
  return p;
}

// Every field of a PDU under decode_espdu.js's keys.
Fields FieldsOf(const EntityStatePdu& p) {
  Fields f;
  f["protocol_version"] = std::to_string(p.protocol_version);
  f["exercise_id"] = std::to_string(p.exercise_id);
  f["pdu_type"] = "1";
  f["protocol_family"] = "1";
  f["timestamp"] = std::to_string(p.timestamp);
  f["length"] = std::to_string(p.WireSize());
  f["pdu_status"] = std::to_string(p.pdu_status);
  f["site"] = std::to_string(p.entity_id.site);
  f["application"] = std::to_string(p.entity_id.application);
  f["entity"] = std::to_string(p.entity_id.entity);
  f["force_id"] = std::to_string(p.force_id);
  f["variable_parameter_count"] = std::to_string(p.variable_parameter_count);
  for (const auto& [prefix, t] :
       {std::pair{"type", p.entity_type}, std::pair{"alt", p.alternative_entity_type}}) {
    const std::string k = prefix;
    f[k + ".kind"] = std::to_string(t.kind);
    f[k + ".domain"] = std::to_string(t.domain);
    f[k + ".country"] = std::to_string(t.country);
    f[k + ".category"] = std::to_string(t.category);
    f[k + ".subcategory"] = std::to_string(t.subcategory);
    f[k + ".specific"] = std::to_string(t.specific);
    f[k + ".extra"] = std::to_string(t.extra);
  }
  auto v3 = [&](const std::string& k, double x, double y, double z) {
    f[k + ".x"] = Number(x);
    f[k + ".y"] = Number(y);
    f[k + ".z"] = Number(z);
  };
  v3("velocity", p.linear_velocity.x(), p.linear_velocity.y(), p.linear_velocity.z());
  v3("location", p.location.x(), p.location.y(), p.location.z());
  f["orientation.psi"] = Number(p.orientation.psi);
  f["orientation.theta"] = Number(p.orientation.theta);
  f["orientation.phi"] = Number(p.orientation.phi);
  f["appearance"] = std::to_string(p.appearance);
  f["dr.algorithm"] = std::to_string(int(p.dead_reckoning_algorithm));
  f["dr.parameters"] = Hex(p.dead_reckoning_parameters.data(), 15);
  v3("acceleration", p.linear_acceleration.x(), p.linear_acceleration.y(),
     p.linear_acceleration.z());
  v3("angular_velocity", p.angular_velocity.x(), p.angular_velocity.y(), p.angular_velocity.z());
  f["marking.charset"] = std::to_string(p.marking_character_set);
  f["marking"] = Hex(reinterpret_cast<const std::uint8_t*>(p.marking.data()), 11);
  f["capabilities"] = std::to_string(p.capabilities);
  for (int i = 0; i < p.variable_parameter_count; ++i) {
    const auto& o = p.variable_parameters[std::size_t(i)].octets;
    const std::string k = "vp" + std::to_string(i);
    std::uint64_t bits = 0;
    for (int b = 0; b < 8; ++b) bits = bits << 8 | o[std::size_t(1 + b)];
    double f64;
    std::memcpy(&f64, &bits, sizeof f64);
    f[k + ".record_type"] = std::to_string(o[0]);
    f[k + ".f64"] = Number(f64);
    f[k + ".u32"] = std::to_string(std::uint32_t(o[9]) << 24 | std::uint32_t(o[10]) << 16 |
                                   std::uint32_t(o[11]) << 8 | o[12]);
    f[k + ".u16"] = std::to_string(o[13] << 8 | o[14]);
    f[k + ".u8"] = std::to_string(o[15]);
  }
  return f;
}

Fields ParseFields(const std::string& text) {
  Fields f;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space != std::string::npos) f[line.substr(0, space)] = line.substr(space + 1);
  }
  return f;
}

// Same text, or the same number written differently ("1.5" and "1.5000000000000000").
bool SameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a;
  char* end_b;
  const double x = std::strtod(a.c_str(), &end_a);
  const double y = std::strtod(b.c_str(), &end_b);
  return *end_a == '\0' && *end_b == '\0' && !a.empty() && !b.empty() && x == y;
}

void ExpectSameFields(const Fields& expected, const Fields& actual, const std::string& what) {
  for (const auto& [key, value] : expected) {
    const auto it = actual.find(key);
    if (it == actual.end()) {
      ADD_FAILURE() << what << ": field " << key << " missing";
    } else {
      EXPECT_TRUE(SameValue(value, it->second))
          << what << ": " << key << " expected " << value << ", got " << it->second;
    }
  }
  EXPECT_EQ(expected.size(), actual.size()) << what;
}

std::vector<std::uint8_t> Encode(const EntityStatePdu& p) {
  std::vector<std::uint8_t> bytes(p.WireSize());
  EXPECT_EQ(EncodeEntityState(p, bytes.data(), bytes.size()), bytes.size());
  return bytes;
}

void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// PDUs to exchange: the published example, a real publisher's PDU, and random ones.
std::vector<EntityStatePdu> SamplePdus() {
  std::vector<EntityStatePdu> pdus;
  EntityStatePdu golden;
  const std::vector<std::uint8_t> g = test::FromHex(test::kGoldenEspduHex);
  EXPECT_EQ(DecodeEntityState(g.data(), g.size(), &golden), DecodeStatus::kOk);
  pdus.push_back(golden);
  std::mt19937 rng(2012);
  for (int i = 0; i < 12; ++i) {
    EntityStatePdu p = test::RandomPdu(rng, 0);
    p.variable_parameter_count = i % 4;
    for (int k = 0; k < p.variable_parameter_count; ++k) {
      p.variable_parameters[std::size_t(k)] =
          MakeParameter(std::uint8_t(k), 0.25 * (i + 1) - k, 0xDEAD0000u + std::uint32_t(i),
                        std::uint16_t(1000 + k), std::uint8_t(i));
    }
    pdus.push_back(p);
  }
  return pdus;
}

void RequireNodeAndOpenDis() {
  if (kNode.empty()) GTEST_SKIP() << "node is not installed (CI: apt-get install -y nodejs npm)";
  std::ifstream package(kNodeModules + "/open-dis/package.json");
  ASSERT_TRUE(package.good()) << "open-dis is not installed under " << kNodeModules
                              << "; the build runs `npm install open-dis@1.3.6` there when npm "
                                 "is found (rebuild target avalon_dis_open_dis)";
}

TEST(DisInterop, OpenDisDecodesOurPdusFieldByField) {
  RequireNodeAndOpenDis();
  if (HasFatalFailure() || IsSkipped()) return;
  const std::string bin = test::TempPath("ours.bin");
  int index = 0;
  for (const EntityStatePdu& p : SamplePdus()) {
    WriteBytes(bin, Encode(p));
    std::string out;
    const int status = test::RunCommand(
        kNode + " " + kScripts + "/decode_espdu.js " + kNodeModules + " " + bin + " 2>&1", &out);
    ASSERT_EQ(status, 0) << out;
    ExpectSameFields(FieldsOf(p), ParseFields(out), "PDU " + std::to_string(index++));
  }
  std::remove(bin.c_str());
}

TEST(DisInterop, WeDecodePdusOpenDisEncodesFieldByField) {
  RequireNodeAndOpenDis();
  if (HasFatalFailure() || IsSkipped()) return;
  const std::string fields_path = test::TempPath("fields.txt");
  const std::string bin = test::TempPath("theirs.bin");
  int index = 0;
  for (const EntityStatePdu& p : SamplePdus()) {
    const Fields fields = FieldsOf(p);
    {
      std::ofstream out(fields_path);
      for (const auto& [key, value] : fields) out << key << ' ' << value << '\n';
    }
    std::string out;
    const int status = test::RunCommand(kNode + " " + kScripts + "/encode_espdu.js " +
                                            kNodeModules + " " + fields_path + " " + bin + " 2>&1",
                                        &out);
    ASSERT_EQ(status, 0) << out;
    const std::vector<std::uint8_t> theirs = ReadBytes(bin);
    EntityStatePdu decoded;
    ASSERT_EQ(DecodeEntityState(theirs.data(), theirs.size(), &decoded), DecodeStatus::kOk)
        << "PDU " << index;
    ExpectSameFields(fields, FieldsOf(decoded), "PDU " + std::to_string(index));
    // Two independent encoders, one byte stream.
    EXPECT_EQ(Hex(theirs.data(), theirs.size()), test::ToHex(Encode(p).data(), p.WireSize()))
        << "PDU " << index;
    ++index;
  }
  std::remove(fields_path.c_str());
  std::remove(bin.c_str());
}

TEST(DisInterop, TsharkDissectsACaptureOfOurTraffic) {
  if (kTshark.empty()) GTEST_SKIP() << "tshark is not installed (CI: apt-get install -y tshark)";
  // Traffic from a real publisher: a DSRV turning and accelerating for 60 s at 50 Hz.
  DisPublisherSettings ps;
  ps.origin = {36.6, -121.9, 0};
  ps.udp.mode = UdpMode::kUnicast;
  ps.udp.destination = "127.0.0.1";
  ps.udp.destination_port = 9;  // discard: nobody needs to listen
  DisPublisher publisher(ps);
  DisEntitySettings es;
  es.id = {1, 2, 3};
  es.marking = "DSRV-1";
  const int dsrv = publisher.AddEntity(es);
  std::vector<std::vector<std::uint8_t>> datagrams;
  std::vector<EntityStatePdu> sent;
  Vector3 p_N(0, 0, 40);
  for (int k = 0; k <= 3000; ++k) {
    VehicleState s;
    s.time = 0.02 * k;
    const double yaw = 0.3 * std::sin(0.05 * s.time);
    const double u = 0.5 + 0.02 * s.time;
    s.R_NS = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    s.nu << u, 0, 0, 0, 0, 0.015 * std::cos(0.05 * s.time);
    p_N += s.R_NS * Vector3(u, 0, 0) * 0.02;
    s.position_ned = p_N;
    if (publisher.Publish(dsrv, s) != UpdateReason::kNone) {
      datagrams.emplace_back(publisher.last_pdu(),
                             publisher.last_pdu() + publisher.last_pdu_size());
      EntityStatePdu decoded;
      ASSERT_EQ(DecodeEntityState(datagrams.back().data(), datagrams.back().size(), &decoded),
                DecodeStatus::kOk);
      sent.push_back(decoded);
    }
  }
  ASSERT_GE(datagrams.size(), 5u);
  const std::string pcap = test::TempPath("dis.pcap");
  ASSERT_TRUE(test::WritePcap(pcap, datagrams, kDisDefaultPort));

  const char* kFieldNames[] = {"dis.proto_ver",
                               "dis.exer_id",
                               "dis.pdu_type",
                               "dis.proto_fam",
                               "dis.pdu_length",
                               "dis.entity_id_site",
                               "dis.entity_id_application",
                               "dis.entity_id_entity",
                               "dis.force_id",
                               "dis.entityKind",
                               "dis.entityDomain",
                               "dis.country",
                               "dis.category.subsurface",
                               "dis.subcategory",
                               "dis.entity_location.x",
                               "dis.entity_location.y",
                               "dis.entity_location.z",
                               "dis.entity_linear_velocity.x",
                               "dis.entity_orientation.psi",
                               "dis.entity_orientation.theta",
                               "dis.entity_orientation.phi",
                               "dis.entity_marking",
                               "_ws.malformed"};
  std::string command = kTshark + " -r " + pcap + " -T fields -E separator=';' -E occurrence=f";
  for (const char* name : kFieldNames) command += std::string(" -e ") + name;
  // stderr kept apart: tshark warns about running as root there.
  const std::string errors = test::TempPath("tshark.err");
  std::string out;
  ASSERT_EQ(test::RunCommand(command + " 2>" + errors, &out), 0) << out;
  std::remove(errors.c_str());
  std::istringstream lines(out);
  std::string line;
  std::size_t row = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(row, sent.size()) << line;
    std::vector<std::string> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ';')) v.push_back(cell);
    v.resize(std::size(kFieldNames));
    const EntityStatePdu& p = sent[row];
    const std::string r = "packet " + std::to_string(row) + ": ";
    EXPECT_EQ(v[0], "7") << r << line;
    EXPECT_EQ(v[1], "1") << r;
    EXPECT_EQ(v[2], "1") << r;
    EXPECT_EQ(v[3], "1") << r;
    EXPECT_EQ(v[4], "144") << r;
    EXPECT_EQ(v[5], "1") << r;
    EXPECT_EQ(v[6], "2") << r;
    EXPECT_EQ(v[7], "3") << r;
    EXPECT_EQ(v[8], "1") << r;
    EXPECT_EQ(v[9], "1") << r << "kind platform";
    EXPECT_EQ(v[10], "4") << r << "domain subsurface";
    EXPECT_EQ(v[11], "225") << r << "USA";
    EXPECT_EQ(v[12], "7") << r << "SSA";
    EXPECT_EQ(v[13], "3") << r << "DSRV";
    // tshark prints doubles to about 15 significant digits: 1e-6 m at 6e6 m.
    EXPECT_NEAR(std::stod(v[14]), p.location.x(), 1e-6) << r;
    EXPECT_NEAR(std::stod(v[15]), p.location.y(), 1e-6) << r;
    EXPECT_NEAR(std::stod(v[16]), p.location.z(), 1e-6) << r;
    // It prints float fields to 6 significant digits: half a unit in the 6th is < 5e-6 · |x|.
    auto near_float = [](double shown, float value) {
      return std::fabs(shown - double(value)) <= 5e-6 * std::max(1.0, std::fabs(double(value)));
    };
    EXPECT_TRUE(near_float(std::stod(v[17]), p.linear_velocity.x())) << r << v[17];
    EXPECT_TRUE(near_float(std::stod(v[18]), p.orientation.psi)) << r << v[18];
    EXPECT_TRUE(near_float(std::stod(v[19]), p.orientation.theta)) << r << v[19];
    EXPECT_TRUE(near_float(std::stod(v[20]), p.orientation.phi)) << r << v[20];
    EXPECT_EQ(v[21], "DSRV-1") << r;
    EXPECT_EQ(v[22], "") << r << "Wireshark flagged the packet as malformed";
    ++row;
  }
  EXPECT_EQ(row, sent.size());
  std::remove(pcap.c_str());
}

}  // namespace
}  // namespace avalon
