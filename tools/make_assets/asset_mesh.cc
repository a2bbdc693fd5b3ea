#include "asset_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace avalon {
namespace {

constexpr double kFileResolution = 1e-6;    // OFF files keep 6 decimals [m].
constexpr double kMinVertexSpacing = 1e-4;  // Closer vertices would be merged by a welding loader.
constexpr double kMinTriangleHeight =
    1e-5;  // [m]; below this a triangle is numerically degenerate.

std::uint64_t EdgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// Union-find over vertices, to split a mesh into its connected components.
int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

std::string FormatPoint(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%.6f, %.6f, %.6f)", p.x(), p.y(), p.z());
  return buffer;
}

}  // namespace

int AssetMesh::AddVertex(const Eigen::Vector3d& p) {
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

void AssetMesh::AddTriangle(int a, int b, int c) { triangles.push_back({a, b, c}); }

void AssetMesh::AddQuad(int a, int b, int c, int d) {
  AddTriangle(a, b, c);
  AddTriangle(a, c, d);
}

void AssetMesh::Append(const AssetMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) AddTriangle(t[0] + offset, t[1] + offset, t[2] + offset);
}

void AssetMesh::FlipFrom(std::size_t first_triangle) {
  for (std::size_t i = first_triangle; i < triangles.size(); ++i) {
    std::swap(triangles[i][1], triangles[i][2]);
  }
}

double SignedVolume(const AssetMesh& mesh, std::size_t first_triangle) {
  // Sum of the signed tetrahedra (origin, a, b, c): V = 1/6 sum a . (b x c).
  double six_volume = 0.0;
  for (std::size_t i = first_triangle; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_volume / 6.0;
}

void OrientOutward(AssetMesh& mesh, std::size_t first_triangle) {
  if (SignedVolume(mesh, first_triangle) < 0.0) mesh.FlipFrom(first_triangle);
}

void RemoveUnusedVertices(AssetMesh& mesh) {
  std::vector<int> new_index(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    for (int k : t) new_index[k] = 0;
  }
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (new_index[i] < 0) continue;
    new_index[i] = static_cast<int>(kept.size());
    kept.push_back(mesh.vertices[i]);
  }
  for (auto& t : mesh.triangles) {
    for (int& k : t) k = new_index[k];
  }
  mesh.vertices = std::move(kept);
}

void RoundToFileResolution(AssetMesh& mesh) {
  for (auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      double r = std::round(v[k] / kFileResolution) * kFileResolution;
      if (r == 0.0) r = 0.0;  // Turns -0 into +0 so that it prints as 0.000000.
      v[k] = r;
    }
  }
}

std::vector<std::string> CheckClosedMesh(const AssetMesh& mesh) {
  std::vector<std::string> problems;
  const int n = static_cast<int>(mesh.vertices.size());
  if (n == 0 || mesh.triangles.empty()) {
    problems.push_back("the mesh is empty");
    return problems;
  }
  for (int i = 0; i < n; ++i) {
    if (!mesh.vertices[i].allFinite()) {
      problems.push_back("vertex " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k : mesh.triangles[i]) {
      if (k < 0 || k >= n) {
        problems.push_back("triangle " + std::to_string(i) + " has vertex index " +
                           std::to_string(k) + " out of range [0, " + std::to_string(n) + ")");
      }
    }
  }
  if (!problems.empty()) return problems;
  std::vector<bool> used(n, false);
  for (const auto& t : mesh.triangles) {
    for (int k : t) used[k] = true;
  }
  const int unused = static_cast<int>(std::count(used.begin(), used.end(), false));
  if (unused > 0) {
    const int first = static_cast<int>(std::find(used.begin(), used.end(), false) - used.begin());
    problems.push_back(std::to_string(unused) + " vertices are used by no triangle (the first is " +
                       std::to_string(first) + ")");
  }

  // Near-coincident vertices: hash into cells of the minimum spacing, compare with neighbours.
  std::map<std::tuple<long long, long long, long long>, std::vector<int>> cells;
  auto cell_of = [](const Eigen::Vector3d& p) {
    return std::make_tuple(static_cast<long long>(std::floor(p.x() / kMinVertexSpacing)),
                           static_cast<long long>(std::floor(p.y() / kMinVertexSpacing)),
                           static_cast<long long>(std::floor(p.z() / kMinVertexSpacing)));
  };
  for (int i = 0; i < n; ++i) cells[cell_of(mesh.vertices[i])].push_back(i);
  int close_pairs = 0;
  for (int i = 0; i < n && close_pairs < 5; ++i) {
    const auto [cx, cy, cz] = cell_of(mesh.vertices[i]);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(std::make_tuple(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j <= i) continue;
            if ((mesh.vertices[i] - mesh.vertices[j]).norm() < kMinVertexSpacing) {
              ++close_pairs;
              problems.push_back("vertices " + std::to_string(i) + " and " + std::to_string(j) +
                                 " coincide at " + FormatPoint(mesh.vertices[i]));
            }
          }
        }
      }
    }
  }

  // Degenerate triangles: height onto the longest edge.
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double twice_area = (b - a).cross(c - a).norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (!(longest > 0.0) || twice_area / longest < kMinTriangleHeight) {
      problems.push_back("triangle " + std::to_string(i) + " is degenerate near " + FormatPoint(a));
    }
  }

  // Each directed edge exactly once, its reverse exactly once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[EdgeKey(t[k], t[(k + 1) % 3])];
  }
  int edge_problems = 0;
  for (const auto& [key, count] : directed) {
    const int a = static_cast<int>(key >> 32);
    const int b = static_cast<int>(key & 0xffffffffu);
    const auto reverse = directed.find(EdgeKey(b, a));
    const int reverse_count = reverse == directed.end() ? 0 : reverse->second;
    std::string what;
    if (count > 1) {
      what = "is used " + std::to_string(count) +
             " times in the same direction (inconsistent "
             "winding or a non-manifold edge)";
    } else if (reverse_count == 0) {
      what = "has no opposite neighbour (the mesh is open there)";
    }
    if (!what.empty() && edge_problems++ < 10) {
      problems.push_back("edge " + std::to_string(a) + "->" + std::to_string(b) + " at " +
                         FormatPoint(mesh.vertices[a]) + " " + what);
    }
  }
  if (edge_problems > 10) {
    problems.push_back(std::to_string(edge_problems - 10) + " more edge problems");
  }
  if (!problems.empty()) return problems;

  // Each connected component must enclose a positive volume (outward winding).
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.triangles) {
    parent[FindRoot(parent, t[1])] = FindRoot(parent, t[0]);
    parent[FindRoot(parent, t[2])] = FindRoot(parent, t[0]);
  }
  std::map<int, double> six_volume;
  for (const auto& t : mesh.triangles) {
    six_volume[FindRoot(parent, t[0])] +=
        mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  for (const auto& [root, v6] : six_volume) {
    if (!(v6 > 0.0)) {
      problems.push_back("the component containing vertex " + std::to_string(root) + " at " +
                         FormatPoint(mesh.vertices[root]) +
                         " encloses a non-positive volume (inside-out)");
    }
  }
  return problems;
}

Bounds ComputeBounds(const AssetMesh& mesh) {
  Bounds b;
  if (mesh.vertices.empty()) return b;
  b.min = b.max = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

std::string ToOffText(const AssetMesh& mesh) {
  std::string text = "OFF\n" + std::to_string(mesh.vertices.size()) + " " +
                     std::to_string(mesh.triangles.size()) + " 0\n";
  text.reserve(text.size() + mesh.vertices.size() * 40 + mesh.triangles.size() * 24);
  char buffer[128];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buffer, sizeof(buffer), "%.6f %.6f %.6f\n", v.x(), v.y(), v.z());
    text += buffer;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(buffer, sizeof(buffer), "3 %d %d %d\n", t[0], t[1], t[2]);
    text += buffer;
  }
  return text;
}

bool ParseOffText(const std::string& text, AssetMesh* mesh, std::string* error) {
  *mesh = AssetMesh();
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  // Next line with content, skipping blank lines and '#' comments.
  auto next_line = [&](std::istringstream* fields) {
    while (std::getline(in, line)) {
      ++line_number;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      fields->clear();
      fields->str(line);
      return true;
    }
    return false;
  };
  auto fail = [&](const std::string& what) {
    *error = "line " + std::to_string(line_number) + ": " + what;
    return false;
  };
  std::istringstream fields;
  if (!next_line(&fields)) return fail("no 'OFF' header (the text is empty)");
  std::string header;
  fields >> header;
  if (header != "OFF") return fail("expected 'OFF', found '" + header + "'");
  long long vertex_count = -1;
  long long face_count = -1;
  if (!(fields >> vertex_count)) {
    if (!next_line(&fields)) return fail("missing the vertex/face counts (file truncated)");
    fields >> vertex_count;
  }
  if (!(fields >> face_count) || vertex_count < 0 || face_count < 0 || vertex_count > 100000000 ||
      face_count > 100000000) {
    return fail("bad vertex/face counts");
  }
  for (long long i = 0; i < vertex_count; ++i) {
    if (!next_line(&fields)) {
      return fail("file truncated: vertex " + std::to_string(i) + " of " +
                  std::to_string(vertex_count) + " missing");
    }
    Eigen::Vector3d p;
    if (!(fields >> p.x() >> p.y() >> p.z())) {
      return fail("vertex " + std::to_string(i) + " needs three numbers");
    }
    mesh->vertices.push_back(p);
  }
  for (long long i = 0; i < face_count; ++i) {
    if (!next_line(&fields)) {
      return fail("file truncated: face " + std::to_string(i) + " of " +
                  std::to_string(face_count) + " missing");
    }
    int corners = 0;
    if (!(fields >> corners) || corners < 3) {
      return fail("face " + std::to_string(i) + " needs a corner count of at least 3");
    }
    std::vector<int> index(corners);
    for (int& k : index) {
      if (!(fields >> k)) return fail("face " + std::to_string(i) + " has too few indices");
      if (k < 0 || k >= vertex_count) {
        return fail("face " + std::to_string(i) + " has vertex index " + std::to_string(k) +
                    " out of range");
      }
    }
    for (int k = 1; k + 1 < corners; ++k) mesh->AddTriangle(index[0], index[k], index[k + 1]);
  }
  return true;
}

}  // namespace avalon
