#include "avalon/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "avalon/error.h"
#include "avalon/frames.h"
#include "geometry/off_scan.h"

namespace avalon {
namespace {

std::string Str(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// Where the validation is, for error messages: the source name and, when known, the file line each
// triangle came from (OFF files).
struct MeshOrigin {
  std::string source;
  const std::vector<int>* triangle_line = nullptr;  // by original triangle index, or null
  // Vertices the file's faces use, when known (OFF): assimp joins exact duplicates (in float)
  // before validation sees them, so merges are counted against the file instead.
  int file_vertices_used = -1;

  int LineOf(int original_triangle) const {
    if (triangle_line == nullptr || original_triangle < 0 ||
        original_triangle >= int(triangle_line->size())) {
      return 0;
    }
    return (*triangle_line)[original_triangle];
  }
};

// Merges vertices closer than `tolerance` (a hash grid with cells of that size; neighbours in the
// 27 surrounding cells are compared). Returns the number of vertices removed.
int MergeVertices(TriangleMesh* mesh, double tolerance) {
  const int n = int(mesh->vertices.size());
  std::vector<int> remap(n);
  std::vector<Vector3> kept;
  kept.reserve(n);
  const double cell = std::max(tolerance, 1e-300);
  const Vector3 origin = mesh->BoundsMin();
  struct KeyHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
      return std::size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, KeyHash> grid;
  grid.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const Vector3& p = mesh->vertices[i];
    std::array<std::int64_t, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = std::int64_t(std::floor((p[k] - origin[k]) / cell));
    int match = -1;
    for (int dx = -1; dx <= 1 && match < 0; ++dx)
      for (int dy = -1; dy <= 1 && match < 0; ++dy)
        for (int dz = -1; dz <= 1 && match < 0; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if ((kept[j] - p).norm() <= tolerance) {
              match = j;
              break;
            }
          }
        }
    if (match < 0) {
      match = int(kept.size());
      kept.push_back(p);
      grid[key].push_back(match);
    }
    remap[i] = match;
  }
  for (auto& t : mesh->triangles)
    for (int& v : t) v = remap[v];
  const int removed = n - int(kept.size());
  mesh->vertices = std::move(kept);
  return removed;
}

// Drops vertices no triangle uses. Returns how many.
int RemoveUnreferencedVertices(TriangleMesh* mesh) {
  std::vector<int> remap(mesh->vertices.size(), -1);
  std::vector<Vector3> kept;
  for (auto& t : mesh->triangles)
    for (int& v : t) {
      if (remap[v] < 0) {
        remap[v] = int(kept.size());
        kept.push_back(mesh->vertices[v]);
      }
      v = remap[v];
    }
  const int removed = int(mesh->vertices.size() - kept.size());
  mesh->vertices = std::move(kept);
  return removed;
}

double SignedVolume(const TriangleMesh& mesh, const std::vector<int>& triangles) {
  double six_volume = 0;
  for (int t : triangles) {
    const auto& tri = mesh.triangles[t];
    six_volume += mesh.vertices[tri[0]].dot(mesh.vertices[tri[1]].cross(mesh.vertices[tri[2]]));
  }
  return six_volume / 6.0;
}

std::vector<std::string> Validate(TriangleMesh* mesh, const MeshOrigin& origin,
                                  const MeshValidation& settings) {
  const std::string& source = origin.source;
  std::vector<std::string> repairs;
  if (mesh->vertices.empty()) throw ConfigError(source, 0, "vertices", "mesh has no vertices");
  if (mesh->triangles.empty()) throw ConfigError(source, 0, "faces", "mesh has no triangles");
  if (!(settings.merge_tolerance >= 0) || !(settings.min_size > 0) ||
      !(settings.max_size > settings.min_size) || !(settings.degenerate_area_fraction >= 0)) {
    throw std::invalid_argument("MeshValidation: tolerances must be >= 0 and 0 < min < max size");
  }
  const int vertex_count = int(mesh->vertices.size());
  for (int i = 0; i < vertex_count; ++i) {
    if (!mesh->vertices[i].allFinite()) {
      throw ConfigError(source, 0, "vertices",
                        "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  for (int t = 0; t < int(mesh->triangles.size()); ++t) {
    for (int v : mesh->triangles[t]) {
      if (v < 0 || v >= vertex_count) {
        throw ConfigError(source, origin.LineOf(t), "faces",
                          "triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) +
                              ", not in [0, " + std::to_string(vertex_count) + ")");
      }
    }
  }
  const double diagonal = (mesh->BoundsMax() - mesh->BoundsMin()).norm();
  if (diagonal < settings.min_size || diagonal > settings.max_size) {
    throw ConfigError(source, 0, "size",
                      "bounding-box diagonal " + Str(diagonal) + " m is outside the sane range [" +
                          Str(settings.min_size) + ", " + Str(settings.max_size) +
                          "] m (wrong scale or unit?)");
  }

  // Original triangle index of each triangle, so errors after repairs still name the right line.
  std::vector<int> original(mesh->triangles.size());
  for (int t = 0; t < int(original.size()); ++t) original[t] = t;

  if (settings.merge_duplicate_vertices) {
    const int merged = MergeVertices(mesh, settings.merge_tolerance * diagonal);
    if (merged > 0) {
      repairs.push_back("merged " + std::to_string(merged) + " duplicate vertices");
    }
  }
  // Triangles that use a vertex twice have collapsed (zero area, no volume): removing them is safe.
  {
    std::vector<std::array<int, 3>> kept;
    std::vector<int> kept_original;
    for (int t = 0; t < int(mesh->triangles.size()); ++t) {
      const auto& tri = mesh->triangles[t];
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
      kept.push_back(tri);
      kept_original.push_back(original[t]);
    }
    const int removed = int(mesh->triangles.size() - kept.size());
    if (removed > 0) {
      repairs.push_back("removed " + std::to_string(removed) +
                        " collapsed triangles (a vertex used twice)");
    }
    mesh->triangles = std::move(kept);
    original = std::move(kept_original);
  }
  if (mesh->triangles.empty()) {
    throw ConfigError(source, 0, "faces", "mesh has no triangles after removing collapsed ones");
  }
  if (const int unused = RemoveUnreferencedVertices(mesh); unused > 0) {
    repairs.push_back("removed " + std::to_string(unused) + " unused vertices");
  }
  if (origin.file_vertices_used > int(mesh->vertices.size())) {
    repairs.erase(std::remove_if(repairs.begin(), repairs.end(),
                                 [](const std::string& r) { return r.rfind("merged ", 0) == 0; }),
                  repairs.end());
    repairs.insert(repairs.begin(),
                   "merged " +
                       std::to_string(origin.file_vertices_used - int(mesh->vertices.size())) +
                       " duplicate vertices");
  }

  // Degenerate (zero-area) triangles with distinct corners cannot be removed without opening the
  // surface: an error.
  const int triangle_count = int(mesh->triangles.size());
  const double min_area = settings.degenerate_area_fraction * diagonal * diagonal;
  for (int t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh->triangles[t];
    const Vector3& a = mesh->vertices[tri[0]];
    const double area = 0.5 * (mesh->vertices[tri[1]] - a).cross(mesh->vertices[tri[2]] - a).norm();
    if (!(area > min_area)) {
      throw ConfigError(source, origin.LineOf(original[t]), "faces",
                        "triangle " + std::to_string(original[t]) + " is degenerate (area " +
                            Str(area) + " m^2: its corners are collinear)");
    }
  }

  // Edges: each undirected edge must be used by exactly two triangles (closed, manifold).
  // half_edges[(min, max)] lists (triangle, +1 if it runs min→max, -1 otherwise).
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
  for (int t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh->triangles[t][k], b = mesh->triangles[t][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({t, a < b ? 1 : -1});
    }
  }
  for (const auto& [edge, uses] : edges) {
    const int t = uses.front().first;
    if (uses.size() == 1) {
      const Vector3 p = mesh->vertices[edge.first], q = mesh->vertices[edge.second];
      throw ConfigError(source, origin.LineOf(original[t]), "faces",
                        "surface is open: edge from (" + Str(p.x()) + ", " + Str(p.y()) + ", " +
                            Str(p.z()) + ") to (" + Str(q.x()) + ", " + Str(q.y()) + ", " +
                            Str(q.z()) + ") of triangle " + std::to_string(original[t]) +
                            " has no neighbour (a hole; the mesh must be closed)");
    }
    if (uses.size() > 2) {
      throw ConfigError(source, origin.LineOf(original[t]), "faces",
                        "non-manifold edge shared by " + std::to_string(uses.size()) +
                            " triangles (first: triangle " + std::to_string(original[t]) + ")");
    }
  }

  // Orientation: walk each shell from a seed, making every neighbour traverse the shared edge in
  // the opposite direction; then make each shell's volume positive.
  std::vector<int> flip(triangle_count, 0);  // 0 unvisited, +1 keep, -1 flip
  std::vector<int> stack;
  int inconsistent_total = 0;
  for (int seed = 0; seed < triangle_count; ++seed) {
    if (flip[seed] != 0) continue;
    std::vector<int> shell;
    flip[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      shell.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const int a = mesh->triangles[t][k], b = mesh->triangles[t][(k + 1) % 3];
        const auto& uses = edges[{std::min(a, b), std::max(a, b)}];
        const auto& self = uses[0].first == t ? uses[0] : uses[1];
        const auto& other = uses[0].first == t ? uses[1] : uses[0];
        // Directions after flips must be opposite: self_dir * flip[t] == -other_dir * flip[o].
        const int wanted = -self.second * flip[t] * other.second;
        if (flip[other.first] == 0) {
          flip[other.first] = wanted;
          stack.push_back(other.first);
        } else if (flip[other.first] != wanted) {
          throw ConfigError(source, origin.LineOf(original[t]), "faces",
                            "surface cannot be oriented consistently (non-orientable, like a "
                            "Möbius strip) near triangle " +
                                std::to_string(original[t]));
        }
      }
    }
    int flipped = 0;
    for (int t : shell) flipped += flip[t] < 0;
    for (int t : shell)
      if (flip[t] < 0) std::swap(mesh->triangles[t][1], mesh->triangles[t][2]);
    const double volume = SignedVolume(*mesh, shell);
    if (volume < 0) {
      // The shell is consistent now but points inward.
      if (flipped == 0 && !settings.fix_inside_out) {
        throw ConfigError(source, origin.LineOf(original[shell.front()]), "faces",
                          "surface is inside-out: its normals point inward (signed volume " +
                              Str(volume) +
                              " m^3); fix the export, or set fix_inside_out to flip it");
      }
      for (int t : shell) std::swap(mesh->triangles[t][1], mesh->triangles[t][2]);
      if (flipped == 0) {
        repairs.push_back("flipped an inside-out shell of " + std::to_string(shell.size()) +
                          " triangles");
      } else {
        flipped = int(shell.size()) - flipped;  // relative to the file's winding
      }
    }
    if (flipped > 0) {
      if (!settings.fix_inconsistent_winding) {
        throw ConfigError(source, origin.LineOf(original[shell.front()]), "faces",
                          std::to_string(flipped) +
                              " triangles are wound against their neighbours (inconsistent "
                              "orientation)");
      }
      inconsistent_total += flipped;
    }
  }
  if (inconsistent_total > 0) {
    repairs.push_back("flipped " + std::to_string(inconsistent_total) +
                      " triangles wound against their neighbours");
  }
  return repairs;
}

}  // namespace

Vector3 TriangleMesh::BoundsMin() const {
  if (vertices.empty()) return Vector3::Zero();
  Vector3 low = vertices.front();
  for (const Vector3& v : vertices) low = low.cwiseMin(v);
  return low;
}

Vector3 TriangleMesh::BoundsMax() const {
  if (vertices.empty()) return Vector3::Zero();
  Vector3 high = vertices.front();
  for (const Vector3& v : vertices) high = high.cwiseMax(v);
  return high;
}

std::vector<std::string> ValidateMesh(TriangleMesh* mesh, std::string_view source,
                                      const MeshValidation& validation) {
  return Validate(mesh, MeshOrigin{std::string(source), nullptr}, validation);
}

LoadedMesh LoadMesh(const MeshImport& import, const MeshValidation& validation) {
  const std::string path = import.path.string();
  if (!(import.scale > 0) || !std::isfinite(import.scale)) {
    throw ConfigError(path, 0, "scale",
                      "scale " + Str(import.scale) + " must be a positive number");
  }
  Matrix3 R_BM;
  try {
    R_BM = RotationFromBodyAxes(import.body_axes) * RotationFromBodyAxes(import.axes).transpose();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path, 0, "axes", e.what());
  }

  // OFF files are checked line by line first (see off_scan.h).
  internal::OffScan scan;
  const bool is_off = internal::IsOffPath(path);
  if (is_off) scan = internal::ScanOffFile(path);

  Assimp::Importer importer;
  // No post-processing that merges or drops data silently: vertices are joined (exact duplicates
  // only, which OFF's per-face vertices need) and polygons triangulated; validation does the rest.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) {
    throw ConfigError(path, 0, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  }

  LoadedMesh loaded;
  TriangleMesh& mesh = loaded.mesh;
  int skipped_primitives = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = int(mesh.vertices.size());
    for (unsigned i = 0; i < part->mNumVertices; ++i) {
      const aiVector3D& v = part->mVertices[i];
      mesh.vertices.push_back(import.scale *
                              (R_BM * Vector3(double(v.x), double(v.y), double(v.z))));
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_primitives;  // points and lines carry no surface
        continue;
      }
      mesh.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                                base + int(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw ConfigError(path, 0, "faces", "mesh file has no triangles");
  if (skipped_primitives > 0) {
    loaded.repairs.push_back("ignored " + std::to_string(skipped_primitives) +
                             " point and line primitives");
  }
  const std::vector<int>* lines = nullptr;
  if (is_off) {
    if (int(mesh.triangles.size()) != scan.triangle_count) {
      throw ConfigError(path, 0, "faces",
                        "assimp read " + std::to_string(mesh.triangles.size()) +
                            " triangles where the file's faces make " +
                            std::to_string(scan.triangle_count));
    }
    lines = &scan.triangle_line;
  }
  MeshOrigin origin{path, lines};
  if (is_off) origin.file_vertices_used = scan.vertices_used;
  std::vector<std::string> repairs = Validate(&mesh, origin, validation);
  loaded.repairs.insert(loaded.repairs.end(), repairs.begin(), repairs.end());
  return loaded;
}

void TranslateMesh(TriangleMesh* mesh, const Vector3& offset) {
  for (Vector3& v : mesh->vertices) v += offset;
}

void RotateMesh(TriangleMesh* mesh, const Matrix3& R) {
  for (Vector3& v : mesh->vertices) v = R * v;
}

}  // namespace avalon
