#include "geometry/mesh_import_config.h"

#include <stdexcept>
#include <string>

#include "avalon/frames.h"

namespace avalon::internal {

MeshImport ReadMeshImport(const ConfigTable& table, std::string_view body_axes) {
  MeshImport import;
  import.path = table.GetPath("path");
  import.scale = table.GetDouble("scale", 1.0);
  if (!(import.scale > 0)) table.Fail("scale", "must be positive (metres per mesh unit)");
  import.axes = table.GetString("axes", "FLU");
  try {
    RotationFromBodyAxes(import.axes);
  } catch (const std::invalid_argument& e) {
    table.Fail("axes", e.what());
  }
  import.body_axes = std::string(body_axes);
  table.CheckNoUnknownKeys();
  return import;
}

}  // namespace avalon::internal
