// Triangle meshes: loading (OFF and any format assimp reads), scale and axis mapping, validation
// and safe repair.
//
// A mesh handed to the rest of the geometry subsystem is closed (every edge shared by exactly two
// triangles), consistently oriented with outward normals (counter-clockwise seen from outside, so
// its signed volume is positive), free of NaN and collapsed triangles, and of a sane size.
// LoadMesh() and ValidateMesh() guarantee that or throw ConfigError.
//
// Frames: a mesh file has its own axes; MeshImport::axes names where each file axis points (letters
// as in RotationFromBodyAxes: F/A, R/L, D/U), MeshImport::body_axes where each axis of the frame
// the loaded mesh is expressed in points (the vehicle's Bullet body axes, "FLU" for Avalon's
// assets). The loaded mesh keeps the file's origin (for Avalon's assets: on the hull axis at
// mid-length); move it with TranslateMesh() to put the centre of mass at the origin.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/types.h"

namespace avalon {

/// An indexed triangle mesh [m]. Triangles list vertex indices counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<int, 3>> triangles;

  /// Axis-aligned bounds of the vertices [m]; zero for an empty mesh.
  Vector3 BoundsMin() const;
  Vector3 BoundsMax() const;
};

/// How to read a mesh file: which file, its unit and its axes. Maps 1:1 onto a `[mesh]` table of a
/// vehicle or scene file (`path`, `scale`, `axes`, `body_axes`).
struct MeshImport {
  std::filesystem::path path;  ///< mesh file; format from its contents and extension
  double scale = 1.0;          ///< metres per file unit, > 0 (0.001 for a file in millimetres)
  std::string axes = "FLU";    ///< where the file's x, y, z axes point (F/A, R/L, D/U)
  std::string body_axes =
      "FLU";  ///< where the loaded mesh's axes point (the vehicle's `body_axes`)
};

/// What validation checks and what it may repair.
struct MeshValidation {
  /// Merge vertices closer than `merge_tolerance` × the bounding-box diagonal (safe: the surface
  /// does not change); collapsed triangles that this leaves are removed.
  bool merge_duplicate_vertices = true;
  double merge_tolerance = 1e-9;  ///< relative to the bounding-box diagonal, >= 0
  /// Flip triangles whose winding disagrees with their neighbours' (safe on a closed manifold mesh:
  /// the orientation of one triangle fixes all others of its shell).
  bool fix_inconsistent_winding = true;
  /// Flip a wholly inside-out shell (negative volume). Off by default: an inside-out file usually
  /// means a wrong export or axis mapping, which the user should hear about.
  bool fix_inside_out = false;
  double min_size = 1e-3;  ///< smallest allowed bounding-box diagonal [m]
  double max_size = 1e4;   ///< largest allowed bounding-box diagonal [m]
  /// A triangle whose area is below this fraction of diagonal² is degenerate (an error).
  double degenerate_area_fraction = 1e-14;
};

/// A loaded, validated mesh and the repairs made to it (one sentence each, for a log).
struct LoadedMesh {
  TriangleMesh mesh;
  std::vector<std::string> repairs;
};

/// Loads a mesh file through assimp, applies scale and axis mapping, validates and repairs it.
/// OFF files are first checked line by line (assimp's OFF reader drops bad data silently and aborts
/// on a truncated file), so their errors carry a line number. All meshes of a multi-mesh file are
/// merged. Throws ConfigError naming the file (line, or 0 when no line applies) for an unreadable,
/// empty, truncated or malformed file, NaN or infinite coordinates, indices out of range, an open
/// or non-manifold or inside-out surface, degenerate triangles, or a size outside the allowed
/// range; and for a bad scale or axes string (field "scale" / "axes").
LoadedMesh LoadMesh(const MeshImport& import, const MeshValidation& validation = {});

/// Validates and repairs a mesh made in code; `source` names it in errors (ConfigError, line 0).
/// Returns the repairs made.
std::vector<std::string> ValidateMesh(TriangleMesh* mesh, std::string_view source,
                                      const MeshValidation& validation = {});

/// Moves every vertex by `offset` [m] (e.g. minus the centroid, to put the centre of mass at the
/// origin as Bullet's body frame requires).
void TranslateMesh(TriangleMesh* mesh, const Vector3& offset);

/// Rotates every vertex: v ← R v (R a rotation).
void RotateMesh(TriangleMesh* mesh, const Matrix3& R);

}  // namespace avalon
