// Malformed, truncated and hostile datagrams: refused with a reason, never a crash or a hang.
// Replays tests/dis/corpus/ and a fixed-seed mutation campaign (the deterministic part of the
// libFuzzer target dis_fuzz_decoder).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/dis/listener.h"
#include "dis/dis_test_util.h"

namespace avalon {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> ReadFile(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

fs::path CorpusDir() { return fs::path(AVALON_SOURCE_DIR) / "tests/dis/corpus"; }

DisListenerSettings Settings() {
  DisListenerSettings s;
  s.max_entities = 8;
  return s;
}

void ExpectFinitePoses(const DisListener& listener) {
  for (const RemoteEntity& e : listener.entities()) {
    EXPECT_TRUE(e.position_ned.allFinite());
    EXPECT_TRUE(e.R_NS.allFinite());
    EXPECT_TRUE(e.velocity_ned.allFinite());
  }
}

TEST(DisRobustness, CorpusIsRefusedOrAcceptedAsItsNameSays) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(CorpusDir())) {
    if (entry.path().extension() != ".bin") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    const std::vector<std::uint8_t> bytes = ReadFile(entry.path());
    DisListener listener = DisListener::WithoutSocket(Settings());
    listener.Ingest(bytes.data(), bytes.size(), 0.0);
    listener.Refresh(1.0);
    const DisListener::Statistics& s = listener.statistics();
    const std::uint64_t refused = s.malformed + s.implausible;
    if (name.rfind("valid_", 0) == 0) {
      EXPECT_GE(s.accepted, 1u) << name;
      EXPECT_EQ(refused, 0u) << name;
      EXPECT_EQ(listener.entities().size(), name == "valid_bundle_two_pdus.bin" ? 2u : 1u) << name;
    } else if (name.rfind("hostile_", 0) == 0) {
      EXPECT_EQ(s.accepted, 0u) << name;
      EXPECT_GE(refused, 1u) << name;
      EXPECT_TRUE(listener.entities().empty()) << name;
    } else if (name.rfind("mixed_", 0) == 0) {
      EXPECT_EQ(s.accepted, 1u) << name;
      EXPECT_EQ(refused, 1u) << name;
    } else if (name.rfind("other_", 0) == 0) {
      EXPECT_EQ(s.accepted, 0u) << name;
      EXPECT_EQ(refused, 0u) << name;
      EXPECT_EQ(s.other_pdu_types, 1u) << name;
    } else {
      ADD_FAILURE() << "corpus file without a known prefix: " << name;
    }
    ExpectFinitePoses(listener);
  }
  EXPECT_GE(files, 25);
}

// Mutations of valid datagrams: bit flips, byte overwrites with boundary values, truncations,
// extensions, splices of two PDUs. Fixed seed, so a failure reproduces.
std::vector<std::uint8_t> Mutate(std::vector<std::uint8_t> b, std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 5), byte(0, 255);
  const int n = 1 + int(rng() % 4);
  for (int m = 0; m < n; ++m) {
    const std::size_t at = b.empty() ? 0 : rng() % b.size();
    switch (kind(rng)) {
      case 0:
        if (!b.empty()) b[at] ^= std::uint8_t(1u << (rng() % 8));
        break;
      case 1: {
        static const std::uint8_t kBoundary[] = {0, 1, 0x7F, 0x80, 0xFE, 0xFF};
        if (!b.empty()) b[at] = kBoundary[rng() % 6];
        break;
      }
      case 2:
        b.resize(at);
        break;
      case 3:
        b.insert(b.begin() + std::ptrdiff_t(at), std::size_t(1 + rng() % 32),
                 std::uint8_t(byte(rng)));
        break;
      case 4:  // a hostile length field
        if (b.size() >= 10) {
          const std::uint16_t len = std::uint16_t(rng());
          b[8] = std::uint8_t(len >> 8);
          b[9] = std::uint8_t(len);
        }
        break;
      default:  // a hostile float: NaN, Inf or huge in some 4-byte slot
        if (b.size() >= 4) {
          static const std::uint32_t kFloats[] = {0x7FC00000u, 0x7F800000u, 0xFF800000u,
                                                  0x7F7FFFFFu};
          const std::uint32_t f = kFloats[rng() % 4];
          const std::size_t slot = (rng() % (b.size() / 4)) * 4;
          for (int i = 0; i < 4; ++i) b[slot + std::size_t(i)] = std::uint8_t(f >> (24 - 8 * i));
        }
        break;
    }
  }
  return b;
}

TEST(DisRobustness, RandomMutationsNeverCrashHangOrYieldNonFinitePoses) {
  std::vector<std::vector<std::uint8_t>> seeds;
  for (const auto& entry : fs::directory_iterator(CorpusDir())) {
    if (entry.path().filename().string().rfind("valid_", 0) == 0) {
      seeds.push_back(ReadFile(entry.path()));
    }
  }
  ASSERT_FALSE(seeds.empty());
  std::mt19937 rng(12781);
  DisListener listener = DisListener::WithoutSocket(Settings());
  EntityStatePdu pdu;
  int decoded = 0;
  const int kMutations = 50000;
  for (int i = 0; i < kMutations; ++i) {
    const std::vector<std::uint8_t> b = Mutate(seeds[std::size_t(i) % seeds.size()], rng);
    if (DecodeEntityState(b.data(), b.size(), &pdu) == DecodeStatus::kOk) {
      ++decoded;
      EXPECT_LE(pdu.WireSize(), b.size());
    }
    listener.Ingest(b.data(), b.size(), 0.01 * i);
    if (i % 100 == 0) listener.Refresh(0.01 * i);
    ASSERT_LE(listener.entities().size(), 8u);
  }
  listener.Refresh(0.01 * kMutations);
  ExpectFinitePoses(listener);
  const DisListener::Statistics& s = listener.statistics();
  EXPECT_EQ(s.datagrams, std::uint64_t(kMutations));
  // Both outcomes must occur, or the campaign is not exercising anything.
  EXPECT_GT(decoded, 1000);
  EXPECT_GT(s.malformed, 1000u);
  EXPECT_GT(s.implausible, 10u);
}

TEST(DisRobustness, AFloodOfNewEntitiesIsCappedAtMaxEntities) {
  const std::vector<std::uint8_t> golden = test::FromHex(test::kGoldenEspduHex);
  DisListener listener = DisListener::WithoutSocket(Settings());
  for (int id = 1; id <= 1000; ++id) {
    std::vector<std::uint8_t> b = golden;
    b[16] = std::uint8_t(id >> 8);
    b[17] = std::uint8_t(id);
    listener.Ingest(b.data(), b.size(), 0.0);
  }
  EXPECT_EQ(listener.entities().size(), 8u);
  EXPECT_EQ(listener.statistics().over_capacity, 992u);
}

}  // namespace
}  // namespace avalon
