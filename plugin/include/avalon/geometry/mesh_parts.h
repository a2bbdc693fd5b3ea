// Parts of a mesh for collision: the closed shells a mesh file holds (a DSRV hull, its skirt ring
// and its shroud; a submarine's hull, sail, planes, rudders and seats), and a ring cut into
// convex sectors.
//
// Frames: everything stays in the mesh's own frame and units (metres), as loaded (triangle_mesh.h).
#pragma once

#include <vector>

#include "avalon/geometry/triangle_mesh.h"
#include "avalon/types.h"

namespace avalon {

/// The mesh's connected shells (triangles joined through shared vertices), each with its own
/// compacted vertex list, in the order of each shell's first triangle in the mesh (deterministic).
std::vector<TriangleMesh> SplitShells(const TriangleMesh& mesh);

/// Convex pieces of a ring about `axis` through `center` (a skirt, a hatch coaming): the ring's
/// vertices grouped by their angle about the axis into `sectors` consecutive groups of the
/// mesh's own distinct angles, each group sharing its boundary angle with the next, so that the
/// pieces' convex hulls cover the ring without gaps. Each piece's outer face is the mesh's; its
/// inner face is a chord of the ring's inner circle, deeper into the opening by at most
/// r_inner (1 − cos(π / sectors)). `angle_tolerance` [rad] merges vertex angles closer than it.
/// Throws std::invalid_argument if `sectors` < 3 or the ring has fewer distinct angles than
/// sectors.
std::vector<std::vector<Vector3>> RingSectorPieces(const TriangleMesh& ring, const Vector3& center,
                                                   const Vector3& axis, int sectors,
                                                   double angle_tolerance = 1e-6);

}  // namespace avalon
