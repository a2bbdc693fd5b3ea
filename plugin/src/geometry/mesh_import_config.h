// Reading a MeshImport from a vehicle or scene file's `[mesh]` table, so the file declares its
// mesh's unit and axes:
//
//   [mesh]
//   path = "../meshes/dsrv_hull.off"   # relative to the file
//   scale = 1.0                        # metres per mesh unit (optional, default 1)
//   axes = "FLU"                       # where the mesh file's x, y, z point (optional)
//
// `body_axes` is not read here: it is the vehicle's own `body_axes`, passed in by the caller.
#pragma once

#include <string_view>

#include "avalon/geometry/triangle_mesh.h"
#include "internal/config_reader.h"

namespace avalon::internal {

/// Throws ConfigError (file, line, "mesh.scale" ...) for a missing path, a non-positive scale, axes
/// that are not three right-handed letters, or an unknown key.
MeshImport ReadMeshImport(const ConfigTable& table, std::string_view body_axes = "FLU");

}  // namespace avalon::internal
