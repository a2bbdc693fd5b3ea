// The `[mesh]` table of a vehicle or scene file: path, scale and axes.
#include "geometry/mesh_import_config.h"

#include <gtest/gtest.h>

#include "avalon/error.h"

namespace avalon::internal {
namespace {

MeshImport Read(const std::string& text) {
  const ConfigDocument doc = ConfigDocument::FromString(text, "vehicle.toml");
  const ConfigTable root(doc.root(), doc, "");
  return ReadMeshImport(root.GetTable("mesh"), "FLU");
}

TEST(MeshImportConfig, ReadsPathScaleAndAxes) {
  const MeshImport import = Read("[mesh]\npath = \"hull.off\"\nscale = 0.001\naxes = \"RFU\"\n");
  EXPECT_EQ(import.path.filename(), "hull.off");
  EXPECT_EQ(import.scale, 0.001);
  EXPECT_EQ(import.axes, "RFU");
  EXPECT_EQ(import.body_axes, "FLU");
}

TEST(MeshImportConfig, DefaultsToMetresAndFluAxes) {
  const MeshImport import = Read("[mesh]\npath = \"hull.off\"\n");
  EXPECT_EQ(import.scale, 1.0);
  EXPECT_EQ(import.axes, "FLU");
}

TEST(MeshImportConfig, NamesTheLineAndFieldOfABadValue) {
  const auto expect_error = [](const std::string& text, int line, const std::string& field) {
    try {
      Read(text);
      ADD_FAILURE() << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "vehicle.toml");
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  expect_error("[mesh]\npath = \"a.off\"\nscale = -2\n", 3, "mesh.scale");
  expect_error("[mesh]\npath = \"a.off\"\naxes = \"FLD\"\n", 3, "mesh.axes");
  expect_error("[mesh]\npath = \"a.off\"\nscael = 2\n", 3, "mesh.scael");
}

}  // namespace
}  // namespace avalon::internal
