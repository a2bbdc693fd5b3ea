// Shared helpers for the DIS tests: the published golden PDU, hex, random PDUs, pcap files.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/dis/entity_state_pdu.h"

namespace avalon::test {

/// The worked DIS 7 example of docs/references.md §7: produced identically
/// by a hand encoder and by open-dis 1.3.6 (site 1, application 2, entity 3, DSRV, DRM_RVW).
inline constexpr std::string_view kGoldenEspduHex =
    "07010101800000010090000000010002000301000104"
    "00e107030000010400e1070300003fc00000be80"
    "00003e000000c144a73c0fbe76c9c1504053a0000000414da487e00000003f000000be0000003d80000000"
    "000000040000000000000000000000000000003c23d70a3ca3d70a3cf5c28f3a83126f3b03126f3b449ba6"
    "01445352562d31000000000000000000";

std::vector<std::uint8_t> FromHex(std::string_view hex);
std::string ToHex(const std::uint8_t* data, std::size_t size);

/// A PDU with every field set to a random value (finite, plausible floats), for round trips.
EntityStatePdu RandomPdu(std::mt19937& rng, int variable_parameters);

/// Writes datagrams as UDP 127.0.0.1:port → 127.0.0.1:port in a pcap file (LINKTYPE_RAW).
bool WritePcap(const std::string& path, const std::vector<std::vector<std::uint8_t>>& datagrams,
               std::uint16_t port);

/// Runs a shell command, returns its exit status and its standard output.
int RunCommand(const std::string& command, std::string* output);

/// A fresh path under the test's temporary directory.
std::string TempPath(const std::string& name);

}  // namespace avalon::test
