#include "dis/dis_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace avalon::test {

std::vector<std::uint8_t> FromHex(std::string_view hex) {
  std::vector<std::uint8_t> out;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  int high = -1;
  for (char c : hex) {
    const int v = nibble(c);
    if (v < 0) continue;
    if (high < 0) {
      high = v;
    } else {
      out.push_back(std::uint8_t(high * 16 + v));
      high = -1;
    }
  }
  return out;
}

std::string ToHex(const std::uint8_t* data, std::size_t size) {
  static const char* kDigits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < size; ++i) {
    s += kDigits[data[i] >> 4];
    s += kDigits[data[i] & 15];
  }
  return s;
}

EntityStatePdu RandomPdu(std::mt19937& rng, int variable_parameters) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> word(0, 65535);
  std::uniform_real_distribution<float> small(-100.0f, 100.0f);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f);
  std::uniform_real_distribution<double> big(-7e6, 7e6);
  auto u8 = [&] { return std::uint8_t(byte(rng)); };
  auto u16 = [&] { return std::uint16_t(word(rng)); };
  auto u32 = [&] { return std::uint32_t(word(rng)) << 16 | std::uint32_t(word(rng)); };
  auto type = [&] { return EntityType{u8(), u8(), u16(), u8(), u8(), u8(), u8()}; };
  EntityStatePdu p;
  p.protocol_version = 7;
  p.exercise_id = std::uint8_t(1 + byte(rng) % 255);
  p.timestamp = u32();
  p.pdu_status = u8();
  p.entity_id = {u16(), u16(), u16()};
  p.force_id = u8();
  p.entity_type = type();
  p.alternative_entity_type = type();
  p.linear_velocity = {small(rng), small(rng), small(rng)};
  p.location = {big(rng), big(rng), big(rng)};
  p.orientation = {angle(rng), angle(rng) / 2, angle(rng)};
  p.appearance = u32();
  p.dead_reckoning_algorithm = DeadReckoningAlgorithm(1 + byte(rng) % 9);
  for (auto& b : p.dead_reckoning_parameters) b = u8();
  p.linear_acceleration = {small(rng), small(rng), small(rng)};
  p.angular_velocity = {angle(rng), angle(rng), angle(rng)};
  p.marking_character_set = 1;
  const char* kChars = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-";
  std::string marking;
  const int length = 1 + byte(rng) % 11;
  for (int i = 0; i < length; ++i) marking += kChars[byte(rng) % 37];
  p.SetMarking(marking);
  p.capabilities = u32();
  p.variable_parameter_count = variable_parameters;
  for (int i = 0; i < variable_parameters; ++i) {
    for (auto& b : p.variable_parameters[std::size_t(i)].octets) b = u8();
  }
  return p;
}

namespace {
void Put16(std::vector<std::uint8_t>& v, std::uint16_t x) {  // big-endian, for IP and UDP
  v.push_back(std::uint8_t(x >> 8));
  v.push_back(std::uint8_t(x));
}
void PutLe32(std::ofstream& f, std::uint32_t x) {  // pcap headers in little-endian
  for (int i = 0; i < 4; ++i) f.put(char((x >> (8 * i)) & 0xFF));
}
void PutLe16(std::ofstream& f, std::uint16_t x) {
  f.put(char(x & 0xFF));
  f.put(char(x >> 8));
}
}  // namespace

bool WritePcap(const std::string& path, const std::vector<std::vector<std::uint8_t>>& datagrams,
               std::uint16_t port) {
  std::ofstream f(path, std::ios::binary);
  if (!f) return false;
  // pcap global header: magic, version 2.4, zone, sigfigs, snaplen, LINKTYPE_RAW (101).
  PutLe32(f, 0xA1B2C3D4u);
  PutLe16(f, 2);
  PutLe16(f, 4);
  PutLe32(f, 0);
  PutLe32(f, 0);
  PutLe32(f, 65535);
  PutLe32(f, 101);
  std::uint32_t seconds = 1700000000;
  for (const auto& payload : datagrams) {
    std::vector<std::uint8_t> packet;
    const std::uint16_t total = std::uint16_t(20 + 8 + payload.size());
    // IPv4 header (RFC 791), 127.0.0.1 → 127.0.0.1, protocol 17 (UDP).
    packet = {0x45, 0x00};
    Put16(packet, total);
    Put16(packet, 0);
    Put16(packet, 0x4000);
    packet.push_back(64);
    packet.push_back(17);
    Put16(packet, 0);
    for (int k = 0; k < 2; ++k) packet.insert(packet.end(), {127, 0, 0, 1});
    std::uint32_t sum = 0;
    for (int i = 0; i < 20; i += 2) sum += std::uint32_t(packet[i] << 8 | packet[i + 1]);
    while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
    packet[10] = std::uint8_t(~sum >> 8);
    packet[11] = std::uint8_t(~sum);
    // UDP header (RFC 768); checksum 0 = not computed, legal for IPv4.
    Put16(packet, port);
    Put16(packet, port);
    Put16(packet, std::uint16_t(8 + payload.size()));
    Put16(packet, 0);
    packet.insert(packet.end(), payload.begin(), payload.end());
    PutLe32(f, seconds++);
    PutLe32(f, 0);
    PutLe32(f, std::uint32_t(packet.size()));
    PutLe32(f, std::uint32_t(packet.size()));
    f.write(reinterpret_cast<const char*>(packet.data()), std::streamsize(packet.size()));
  }
  return bool(f);
}

int RunCommand(const std::string& command, std::string* output) {
  output->clear();
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output->append(buffer, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/avalon_dis_" + std::to_string(getpid()) + "_" + name;
}

}  // namespace avalon::test
