// Triangle meshes for the asset generator (its own type, apart from the library's TriangleMesh):
// building, the closed-mesh check, and OFF text.
#ifndef AVALON_TOOLS_MAKE_ASSETS_ASSET_MESH_H_
#define AVALON_TOOLS_MAKE_ASSETS_ASSET_MESH_H_

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace avalon {

/// An indexed triangle mesh in metres, counter-clockwise (outward) winding seen from outside.
/// It may hold several closed components (e.g. hull, skirt ring, shroud).
struct AssetMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< Positions [m], in the mesh frame.
  std::vector<std::array<int, 3>> triangles;  ///< Vertex indices, counter-clockwise from outside.

  int AddVertex(const Eigen::Vector3d& p);
  void AddTriangle(int a, int b, int c);
  /// Adds the quad a-b-c-d (counter-clockwise) as the two triangles a-b-c and a-c-d.
  void AddQuad(int a, int b, int c, int d);
  /// Appends another mesh as further components.
  void Append(const AssetMesh& other);
  /// Reverses the winding of the triangles from index first_triangle on.
  void FlipFrom(std::size_t first_triangle);
};

/// Signed volume [m^3] enclosed by the triangles from first_triangle on (divergence theorem);
/// positive for outward winding.
double SignedVolume(const AssetMesh& mesh, std::size_t first_triangle = 0);

/// Flips the triangles from first_triangle on if they enclose a negative volume, so that a closed
/// component built in either sense ends up facing outward.
void OrientOutward(AssetMesh& mesh, std::size_t first_triangle);

/// Drops the vertices no triangle uses (e.g. inside a tunnel opening) and renumbers the rest,
/// keeping their order.
void RemoveUnusedVertices(AssetMesh& mesh);

/// Rounds every coordinate to the micrometre the OFF file keeps, so that the checks see exactly
/// what is written (and -0 becomes 0).
void RoundToFileResolution(AssetMesh& mesh);

/// The checks every closed asset mesh must pass. Returns one line per problem, empty if none:
/// finite coordinates; indices in range; every vertex used by a triangle; no two vertices closer
/// than 0.1 mm (a loader that merges duplicates would otherwise change the topology); no degenerate
/// triangle (height onto its longest edge below 10 um); every directed edge used exactly once and
/// its reverse exactly once (closed, consistently oriented, manifold at edges); each connected
/// component encloses a positive volume (outward winding).
std::vector<std::string> CheckClosedMesh(const AssetMesh& mesh);

/// Axis-aligned bounds of the vertices [m].
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};
Bounds ComputeBounds(const AssetMesh& mesh);

/// The mesh as ASCII OFF text: "OFF", counts, one vertex per line (6 decimals), "3 a b c" faces.
std::string ToOffText(const AssetMesh& mesh);

/// Parses ASCII OFF text (triangles, or convex polygons fanned into triangles). On malformed text
/// returns false and sets *error to a message naming the line and what is wrong.
bool ParseOffText(const std::string& text, AssetMesh* mesh, std::string* error);

}  // namespace avalon

#endif  // AVALON_TOOLS_MAKE_ASSETS_ASSET_MESH_H_
