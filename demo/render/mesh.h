// Triangle meshes for the renderer: loaded from OFF files (through assimp) or built from
// primitives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace avalon {

/// An indexed triangle mesh in its own frame M [m]. Normals are per vertex, unit length; the
/// renderer shades both faces, so inconsistent winding in a source file still draws.
struct MeshData {
  std::vector<Eigen::Vector3f> positions;  ///< vertex positions in M [m]
  std::vector<Eigen::Vector3f> normals;    ///< unit normals in M, one per position
  std::vector<std::uint32_t> indices;      ///< three per triangle, into positions

  std::size_t TriangleCount() const { return indices.size() / 3; }
  /// Axis-aligned bounds in M [m]; both zero for an empty mesh.
  Eigen::Vector3f BoundsMin() const;
  Eigen::Vector3f BoundsMax() const;
};

/// Reads an OFF (or any assimp-readable) mesh. Faces are triangulated; shared vertices are split
/// where the face normals differ by more than crease_angle [rad], so hard edges stay hard.
/// Throws avalon::ConfigError naming the file for a missing, empty or malformed file.
MeshData LoadMesh(const std::string& path, float crease_angle = 0.6f);

/// A box centred on the origin with the given half extents [m].
MeshData MakeBox(const Eigen::Vector3f& half_extents);
/// An ellipsoid centred on the origin with semi-axes radii [m] (x, y, z).
MeshData MakeEllipsoid(const Eigen::Vector3f& radii, int segments = 32, int rings = 16);
/// A closed cylinder of the given radius and length [m], axis along z, from z = 0 to z = length.
MeshData MakeCylinder(float radius, float length, int segments = 32);
/// A flat ring (annulus) of the given radii [m] and height [m], axis along z, from z = 0 to
/// z = height: a hatch seat or a skirt rim. inner_radius < outer_radius.
MeshData MakeRing(float inner_radius, float outer_radius, float height, int segments = 32);
/// A square terrain patch in the x-y plane (z up) of side size [m], divisions cells a side, with
/// gentle deterministic undulation of amplitude relief [m].
MeshData MakeTerrain(float size, int divisions, float relief);

/// Which side of a mesh's triangles can ever be seen from outside it.
enum class SurfaceSides {
  kBoth,                 ///< open or inconsistently wound: both sides must be drawn
  kCounterClockwiseOut,  ///< closed, counter-clockwise triangles face out: back faces hidden
  kClockwiseOut,  ///< closed, clockwise triangles face out: front faces (as GL counts) hidden
};

/// Whether every connected part of mesh is a closed surface (vertices at the same position count
/// as one; each edge shared by exactly two triangles that run it in opposite directions) and
/// which winding faces out of every part (by the sign of its enclosed volume). From outside a
/// closed surface a triangle seen from behind is always hidden by the part's own front, so the
/// renderer skips those triangles instead of shading them.
SurfaceSides ClosedSurfaceSides(const MeshData& mesh);

}  // namespace avalon
