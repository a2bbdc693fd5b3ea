#include "geometry/mesh_factory.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <unistd.h>

namespace avalon::testing {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TriangleMesh MakeBox(const Vector3& size) {
  TriangleMesh mesh;
  const Vector3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // Quads listed counter-clockwise seen from outside, split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

TriangleMesh MakeUvSphere(double radius, int rings, int segments) {
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, radius);  // north pole
  for (int i = 1; i < rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      mesh.vertices.emplace_back(radius * std::sin(theta) * std::cos(phi),
                                 radius * std::sin(theta) * std::sin(phi),
                                 radius * std::cos(theta));
    }
  }
  mesh.vertices.emplace_back(0, 0, -radius);  // south pole
  const int south = int(mesh.vertices.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  }
  return mesh;
}

UvSphereTessellation AnalyzeUvSphere(double R, int rings, int segments) {
  UvSphereTessellation out;
  out.inscribed_radius = R;
  for (int i = 0; i < rings; ++i) {
    const double z0 = R * std::cos(kPi * i / rings), z1 = R * std::cos(kPi * (i + 1) / rings);
    const double r0 = R * std::sin(kPi * i / rings), r1 = R * std::sin(kPi * (i + 1) / rings);
    const double A0 = 0.5 * segments * r0 * r0 * std::sin(2 * kPi / segments);
    const double A1 = 0.5 * segments * r1 * r1 * std::sin(2 * kPi / segments);
    out.volume += (z0 - z1) / 3 * (A0 + A1 + std::sqrt(A0 * A1));
    const double a0 = r0 * std::cos(kPi / segments), a1 = r1 * std::cos(kPi / segments);
    const double distance = std::abs(a0 * z1 - a1 * z0) / std::hypot(a0 - a1, z0 - z1);
    out.inscribed_radius = std::min(out.inscribed_radius, distance);
  }
  return out;
}

TriangleMesh MakeCylinder(double radius, double length, int segments) {
  TriangleMesh mesh;
  const double h = 0.5 * length;
  for (int end = 0; end < 2; ++end) {
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      mesh.vertices.emplace_back(end == 0 ? -h : h, radius * std::cos(phi), radius * std::sin(phi));
    }
  }
  mesh.vertices.emplace_back(-h, 0, 0);
  mesh.vertices.emplace_back(h, 0, 0);
  const int aft = 2 * segments, fore = aft + 1;
  for (int j = 0; j < segments; ++j) {
    const int k = (j + 1) % segments;
    // Side quad (aft j, aft k, fore k, fore j), outward.
    mesh.triangles.push_back({j, k, segments + k});
    mesh.triangles.push_back({j, segments + k, segments + j});
    mesh.triangles.push_back({aft, k, j});                         // aft cap, normal -x
    mesh.triangles.push_back({fore, segments + j, segments + k});  // fore cap, normal +x
  }
  return mesh;
}

std::filesystem::path WriteOff(const TriangleMesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh.vertices.size() << " " << mesh.triangles.size() << " 0\n";
  for (const Vector3& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return path;
}

std::filesystem::path WriteText(const std::string& text, const std::filesystem::path& path) {
  std::ofstream(path) << text;
  return path;
}

std::filesystem::path FreshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("avalon_geometry_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace avalon::testing
