// Meshes built in code for the geometry tests, with the construction parameters that the analytic
// oracles need.
#pragma once

#include <filesystem>
#include <string>

#include "avalon/geometry/triangle_mesh.h"

namespace avalon::testing {

/// Box with edge lengths `size` centred at the origin (12 triangles, outward).
TriangleMesh MakeBox(const Vector3& size);

/// UV sphere of radius r: `rings` latitude bands (>= 2) and `segments` longitudes (>= 3), vertices
/// on the sphere at polar angles kπ/rings. Each band is a frustum of a regular pyramid.
TriangleMesh MakeUvSphere(double radius, int rings, int segments);

/// The UV sphere's tessellation, analytically. The polyhedron of MakeUvSphere(R, m, n) is a stack
/// of frusta of regular n-gonal pyramids (rings at z_i = R cos(iπ/m) of circumradius
/// r_i = R sin(iπ/m)), so its volume is exactly Σ h/3 (A_i + A_i+1 + √(A_i A_i+1)) with
/// A_i = n/2 r_i² sin(2π/n). It lies inside the sphere (its vertices are on it) and contains the
/// ball of radius `inscribed_radius`, the least distance from the centre to a face plane; each face
/// is the trapezoid between two rings, whose plane, in the meridian through the face's middle
/// (π/n from the vertices), is the line through (a_i, z_i) and (a_i+1, z_i+1), a_i = r_i cos(π/n).
struct UvSphereTessellation {
  double volume = 0;
  double inscribed_radius = 0;
};
UvSphereTessellation AnalyzeUvSphere(double radius, int rings, int segments);

/// Regular `segments`-gon prism of circumradius r and length L along x, centred at the origin.
TriangleMesh MakeCylinder(double radius, double length, int segments);

/// Writes a mesh as OFF text (triangles) and returns the path.
std::filesystem::path WriteOff(const TriangleMesh& mesh, const std::filesystem::path& path);

/// Writes text to a file and returns the path.
std::filesystem::path WriteText(const std::string& text, const std::filesystem::path& path);

/// A fresh directory under the system temp directory for one test.
std::filesystem::path FreshTempDir(const std::string& name);

}  // namespace avalon::testing
