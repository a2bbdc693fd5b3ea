#include "avalon/geometry/mesh_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace avalon {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<TriangleMesh> SplitShells(const TriangleMesh& mesh) {
  const int n = int(mesh.vertices.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 1; k < 3; ++k) {
      const int a = Find(parent, t[0]), b = Find(parent, t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> shell_of_root(n, -1);
  std::vector<TriangleMesh> shells;
  std::vector<int> local(n, -1);
  for (const auto& t : mesh.triangles) {
    const int root = Find(parent, t[0]);
    if (shell_of_root[root] < 0) {
      shell_of_root[root] = int(shells.size());
      shells.emplace_back();
    }
    TriangleMesh& s = shells[shell_of_root[root]];
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] < 0) {
        local[t[k]] = int(s.vertices.size());
        s.vertices.push_back(mesh.vertices[t[k]]);
      }
      tri[k] = local[t[k]];
    }
    s.triangles.push_back(tri);
  }
  return shells;
}

std::vector<std::vector<Vector3>> RingSectorPieces(const TriangleMesh& ring, const Vector3& center,
                                                   const Vector3& axis, int sectors,
                                                   double angle_tolerance) {
  if (sectors < 3) throw std::invalid_argument("RingSectorPieces: sectors must be >= 3");
  const Vector3 a = axis.normalized();
  const Vector3 e1 = a.unitOrthogonal();
  const Vector3 e2 = a.cross(e1);
  std::vector<double> angle(ring.vertices.size());
  for (size_t i = 0; i < ring.vertices.size(); ++i) {
    const Vector3 d = ring.vertices[i] - center;
    angle[i] = std::atan2(d.dot(e2), d.dot(e1));  // (−π, π]
  }
  std::vector<double> distinct = angle;
  std::sort(distinct.begin(), distinct.end());
  std::vector<double> levels;
  for (double v : distinct) {
    if (levels.empty() || v - levels.back() > angle_tolerance) levels.push_back(v);
  }
  // −π and π are one angle.
  if (levels.size() > 1 && levels.front() + 2 * M_PI - levels.back() <= angle_tolerance) {
    levels.pop_back();
  }
  const int m = int(levels.size());
  if (m < sectors) {
    throw std::invalid_argument(
        "RingSectorPieces: the ring has fewer distinct angles than sectors");
  }
  // Sector k spans levels [b_k, b_{k+1}] (indices, wrapping), both ends included.
  std::vector<int> bounds(sectors + 1);
  for (int k = 0; k <= sectors; ++k) bounds[k] = int((long long)k * m / sectors);
  auto level_of = [&](double v) {
    // The nearest level (wrapping).
    int best = 0;
    double best_d = 1e300;
    const auto it = std::lower_bound(levels.begin(), levels.end(), v);
    const int hi = int(it - levels.begin());
    for (int c : {hi - 1, hi, 0, m - 1}) {
      if (c < 0 || c >= m) continue;
      double d = std::abs(std::remainder(v - levels[c], 2 * M_PI));
      if (d < best_d) best_d = d, best = c;
    }
    return best;
  };
  std::vector<std::vector<Vector3>> pieces(sectors);
  for (size_t i = 0; i < ring.vertices.size(); ++i) {
    const int l = level_of(angle[i]);
    for (int k = 0; k < sectors; ++k) {
      const int lo = bounds[k], hi = bounds[k + 1];  // hi == m wraps to level 0
      const bool inside = (l >= lo && l <= hi) || (hi == m && l == 0);
      if (inside) pieces[k].push_back(ring.vertices[i]);
    }
  }
  return pieces;
}

}  // namespace avalon
