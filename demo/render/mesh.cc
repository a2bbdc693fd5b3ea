#include "render/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <unordered_map>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

#include "avalon/error.h"

namespace avalon {
namespace {

constexpr float kPi = 3.14159265358979f;

// Appends a triangle with a flat normal (used by the primitives with hard edges).
void AddFlatTriangle(MeshData* mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                     const Eigen::Vector3f& c) {
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  const auto base = static_cast<std::uint32_t>(mesh->positions.size());
  for (const Eigen::Vector3f* p : {&a, &b, &c}) {
    mesh->positions.push_back(*p);
    mesh->normals.push_back(n);
  }
  mesh->indices.insert(mesh->indices.end(), {base, base + 1, base + 2});
}

}  // namespace

Eigen::Vector3f MeshData::BoundsMin() const {
  if (positions.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f lo = positions.front();
  for (const auto& p : positions) lo = lo.cwiseMin(p);
  return lo;
}

Eigen::Vector3f MeshData::BoundsMax() const {
  if (positions.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f hi = positions.front();
  for (const auto& p : positions) hi = hi.cwiseMax(p);
  return hi;
}

MeshData LoadMesh(const std::string& path, float crease_angle) {
  if (!std::ifstream(path).good()) throw ConfigError(path, 0, "", "cannot open mesh file");
  Assimp::Importer importer;
  // Each face gets its own vertices first; smooth normals then rejoin faces across soft edges only.
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, crease_angle * 180.0f / kPi);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                aiProcess_DropNormals | aiProcess_FindInvalidData | aiProcess_FindDegenerates |
                aiProcess_SortByPType);
  if (scene == nullptr) throw ConfigError(path, 0, "", importer.GetErrorString());
  MeshData mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if ((in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw ConfigError(path, 0, "vertex " + std::to_string(v), "coordinate is not finite");
      }
      mesh.positions.emplace_back(p.x, p.y, p.z);
      Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
      if (in->HasNormals()) {
        const aiVector3D& q = in->mNormals[v];
        const Eigen::Vector3f candidate(q.x, q.y, q.z);
        if (candidate.allFinite() && candidate.norm() > 0.5f) n = candidate.normalized();
      }
      mesh.normals.push_back(n);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.indices.empty()) throw ConfigError(path, 0, "", "mesh has no triangles");
  return mesh;
}

MeshData MakeBox(const Eigen::Vector3f& half_extents) {
  MeshData mesh;
  const Eigen::Vector3f& h = half_extents;
  // Two triangles per face, counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      Eigen::Vector3f c[4];
      const float us[4] = {-1, 1, 1, -1};
      const float vs[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = sign * h[axis];
        c[k][u] = us[k] * h[u];
        c[k][v] = vs[k] * h[v];
      }
      if (sign > 0) {
        AddFlatTriangle(&mesh, c[0], c[1], c[2]);
        AddFlatTriangle(&mesh, c[0], c[2], c[3]);
      } else {
        AddFlatTriangle(&mesh, c[0], c[2], c[1]);
        AddFlatTriangle(&mesh, c[0], c[3], c[2]);
      }
    }
  }
  return mesh;
}

MeshData MakeEllipsoid(const Eigen::Vector3f& radii, int segments, int rings) {
  MeshData mesh;
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * float(s) / float(segments);
      const Eigen::Vector3f unit(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                 std::cos(theta));
      mesh.positions.push_back(unit.cwiseProduct(radii));
      // The normal of an ellipsoid is the gradient of (x/a)^2 + (y/b)^2 + (z/c)^2.
      mesh.normals.push_back(unit.cwiseQuotient(radii).normalized());
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = std::uint32_t(r) * row + std::uint32_t(s);
      const std::uint32_t b = a + row;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

MeshData MakeCylinder(float radius, float length, int segments) {
  MeshData mesh;
  segments = std::max(segments, 3);
  for (int s = 0; s < segments; ++s) {
    const float a0 = 2.0f * kPi * float(s) / float(segments);
    const float a1 = 2.0f * kPi * float(s + 1) / float(segments);
    const Eigen::Vector3f d0(std::cos(a0), std::sin(a0), 0);
    const Eigen::Vector3f d1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3f top(0, 0, length);
    // Side quad with smooth normals.
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(),
                          {radius * d0, radius * d1, radius * d1 + top, radius * d0 + top});
    mesh.normals.insert(mesh.normals.end(), {d0, d1, d1, d0});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    AddFlatTriangle(&mesh, top, radius * d0 + top, radius * d1 + top);
    AddFlatTriangle(&mesh, Eigen::Vector3f::Zero(), radius * d1, radius * d0);
  }
  return mesh;
}

MeshData MakeRing(float inner_radius, float outer_radius, float height, int segments) {
  MeshData mesh;
  segments = std::max(segments, 3);
  const Eigen::Vector3f top(0, 0, height);
  for (int s = 0; s < segments; ++s) {
    const float a0 = 2.0f * kPi * float(s) / float(segments);
    const float a1 = 2.0f * kPi * float(s + 1) / float(segments);
    const Eigen::Vector3f d0(std::cos(a0), std::sin(a0), 0);
    const Eigen::Vector3f d1(std::cos(a1), std::sin(a1), 0);
    // Outer and inner walls with smooth normals (the inner one facing the axis).
    for (const float r : {outer_radius, inner_radius}) {
      const float side = r == outer_radius ? 1.0f : -1.0f;
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.insert(mesh.positions.end(), {r * d0, r * d1, r * d1 + top, r * d0 + top});
      mesh.normals.insert(mesh.normals.end(), {side * d0, side * d1, side * d1, side * d0});
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    // Top and bottom faces, flat.
    for (const Eigen::Vector3f& z : {top, Eigen::Vector3f::Zero().eval()}) {
      const Eigen::Vector3f a = inner_radius * d0 + z, b = outer_radius * d0 + z;
      const Eigen::Vector3f c = outer_radius * d1 + z, d = inner_radius * d1 + z;
      AddFlatTriangle(&mesh, a, b, c);
      AddFlatTriangle(&mesh, a, c, d);
    }
  }
  return mesh;
}

MeshData MakeTerrain(float size, int divisions, float relief) {
  MeshData mesh;
  divisions = std::max(divisions, 1);
  const float step = size / float(divisions);
  // Sum of a few incommensurate waves: smooth, deterministic, and free of visible tiling.
  auto height = [relief](float x, float y) {
    return relief *
           (0.5f * std::sin(0.11f * x + 0.3f) * std::cos(0.07f * y) +
            0.3f * std::sin(0.23f * y + 0.17f * x) + 0.2f * std::cos(0.41f * x - 0.29f * y));
  };
  for (int j = 0; j <= divisions; ++j) {
    for (int i = 0; i <= divisions; ++i) {
      const float x = -0.5f * size + step * float(i);
      const float y = -0.5f * size + step * float(j);
      mesh.positions.emplace_back(x, y, height(x, y));
      const float e = 0.5f * step;
      const Eigen::Vector3f n(height(x - e, y) - height(x + e, y),
                              height(x, y - e) - height(x, y + e), 2.0f * e);
      mesh.normals.push_back(n.normalized());
    }
  }
  const auto row = static_cast<std::uint32_t>(divisions + 1);
  for (int j = 0; j < divisions; ++j) {
    for (int i = 0; i < divisions; ++i) {
      const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, a + row + 1, a, a + row + 1, a + row});
    }
  }
  return mesh;
}

SurfaceSides ClosedSurfaceSides(const MeshData& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return SurfaceSides::kBoth;
  for (const Eigen::Vector3f& p : mesh.positions) {
    if (!p.allFinite()) return SurfaceSides::kBoth;
  }
  // Weld the vertices that share a position (seams keep separate normals on separate vertices),
  // to a millionth of the mesh's size: a seam closed by sin(2 pi) is 1e-7 off. Two points that
  // round to different cells only make the surface look open, which is the safe answer.
  const float cell = 1e-6f * std::max((mesh.BoundsMax() - mesh.BoundsMin()).maxCoeff(), 1e-6f);
  std::map<std::array<long long, 3>, std::uint32_t> ids;
  std::vector<std::uint32_t> welded(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f q = (mesh.positions[i] / cell).array().round();
    welded[i] =
        ids.emplace(std::array<long long, 3>{(long long)q.x(), (long long)q.y(), (long long)q.z()},
                    std::uint32_t(ids.size()))
            .first->second;
  }
  // Directed edges: in a closed, consistently wound surface each appears once, and so does its
  // reverse. Degenerate triangles (two corners at one position) enclose nothing and are skipped.
  std::unordered_map<std::uint64_t, int> edges;
  std::vector<std::uint32_t> parent(ids.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&parent](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    std::uint32_t v[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t index = mesh.indices[t + std::size_t(k)];
      if (index >= welded.size()) return SurfaceSides::kBoth;
      v[k] = welded[index];
    }
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
    for (int k = 0; k < 3; ++k) {
      if (++edges[key(v[k], v[(k + 1) % 3])] != 1) return SurfaceSides::kBoth;
      parent[root(v[k])] = root(v[(k + 1) % 3]);
    }
  }
  for (const auto& [edge, count] : edges) {
    if (edges.count((edge << 32) | (edge >> 32)) == 0) return SurfaceSides::kBoth;
  }
  // Six times each part's enclosed volume (divergence theorem), counter-clockwise out positive.
  std::unordered_map<std::uint32_t, double> volume;
  double scale = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    volume[root(welded[mesh.indices[t]])] += a.dot(b.cross(c));
    scale = std::max({scale, a.norm(), b.norm(), c.norm()});
  }
  int out_ccw = 0, out_cw = 0;
  for (const auto& [part, v] : volume) {
    // A part flat to rounding (a sheet drawn twice) has no inside: both sides show.
    if (std::abs(v) <= 1e-9 * scale * scale * scale) return SurfaceSides::kBoth;
    (v > 0 ? out_ccw : out_cw) += 1;
  }
  if (out_ccw > 0 && out_cw > 0) return SurfaceSides::kBoth;
  return out_ccw > 0 ? SurfaceSides::kCounterClockwiseOut : SurfaceSides::kClockwiseOut;
}

}  // namespace avalon
