// Every input a fuzzer once found a fault with (tests/fuzz/regressions/<target>/), fed through
// the same entry point in the ordinary suite, so the GCC builds check them too: each must now give
// a ConfigError naming the file, nothing else (docs/reliability.md, "Fuzzing").
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/error.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle_file.h"

namespace avalon {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> Regressions(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(AVALON_SOURCE_DIR) / "tests/fuzz/regressions" / target;
  if (fs::exists(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path());
  }
  return out;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FuzzRegressions, EveryMeshInputGetsAConfigError) {
  for (const fs::path& input : Regressions("mesh")) {
    // The fuzzer wrote each input to a .off file; so does this test.
    const fs::path path = fs::path(::testing::TempDir()) / (input.stem().string() + ".off");
    fs::copy_file(input, path, fs::copy_options::overwrite_existing);
    EXPECT_THROW(LoadMesh({path}), ConfigError) << input;
  }
}

TEST(FuzzRegressions, NulBytesInAnOffFileAreRefusedNamingTheLine) {
  // fuzz_mesh: NULs after a vertex's numbers ended the line for assimp but not for the scan, and
  // assimp aborted the process in its triangulation.
  const fs::path path = fs::path(::testing::TempDir()) / "nul_bytes.off";
  fs::copy_file(
      fs::path(AVALON_SOURCE_DIR) / "tests/fuzz/regressions/mesh/nul_bytes_in_vertex_line.off",
      path, fs::copy_options::overwrite_existing);
  try {
    LoadMesh({path});
    FAIL() << "loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "text");
    EXPECT_NE(std::string(e.what()).find("control byte 0x00"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegressions, EveryVehicleFileInputGetsAConfigError) {
  for (const fs::path& input : Regressions("vehicle_file")) {
    EXPECT_THROW(ParseVehicleModel(Read(input), "fuzz.toml"), ConfigError) << input;
  }
}

TEST(FuzzRegressions, EveryScenarioInputGetsAConfigError) {
  for (const fs::path& input : Regressions("scenario")) {
    EXPECT_THROW(ParseScenario(Read(input), "fuzz.toml", fs::path(AVALON_ASSETS_DIR) / "scenarios"),
                 ConfigError)
        << input;
  }
}

}  // namespace
}  // namespace avalon
