#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d PointOf(const RevolutionFrame& frame, double s, double r, int j, int segments) {
  const double theta = 2.0 * kPi * j / segments;
  return frame.origin + s * frame.axis +
         r * (std::cos(theta) * frame.e1 + std::sin(theta) * frame.e2);
}

}  // namespace

RevolutionFrame FrameAlongX(const Eigen::Vector3d& origin) {
  RevolutionFrame frame;
  frame.origin = origin;
  return frame;
}

RevolutionFrame FrameAlongZ(const Eigen::Vector3d& origin) {
  RevolutionFrame frame;
  frame.origin = origin;
  frame.axis = Eigen::Vector3d::UnitZ();
  frame.e1 = Eigen::Vector3d::UnitX();
  frame.e2 = Eigen::Vector3d::UnitY();
  return frame;
}

RevolvedGrid AddSolidOfRevolution(AssetMesh& mesh, const std::vector<ProfilePoint>& profile,
                                  int segments, const RevolutionFrame& frame,
                                  const std::function<bool(int, int)>& skip) {
  RevolvedGrid grid;
  grid.segments = segments;
  const int n = static_cast<int>(profile.size());
  grid.rings.resize(n);
  grid.poles.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (profile[i].r <= 0.0) {
      grid.poles[i] = mesh.AddVertex(frame.origin + profile[i].s * frame.axis);
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      grid.rings[i].push_back(
          mesh.AddVertex(PointOf(frame, profile[i].s, profile[i].r, j, segments)));
    }
  }
  // Quad (i, j) - (i, j+1) - (i+1, j+1) - (i+1, j): outward for a profile running along +axis.
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j < segments; ++j) {
      if (skip && skip(i, j)) continue;
      const int jn = (j + 1) % segments;
      if (grid.poles[i] >= 0) {
        mesh.AddTriangle(grid.poles[i], grid.rings[i + 1][jn], grid.rings[i + 1][j]);
      } else if (grid.poles[i + 1] >= 0) {
        mesh.AddTriangle(grid.rings[i][j], grid.rings[i][jn], grid.poles[i + 1]);
      } else {
        mesh.AddQuad(grid.rings[i][j], grid.rings[i][jn], grid.rings[i + 1][jn],
                     grid.rings[i + 1][j]);
      }
    }
  }
  return grid;
}

RevolvedGrid AddRing(AssetMesh& mesh, const std::vector<ProfilePoint>& closed_profile, int segments,
                     const RevolutionFrame& frame) {
  const std::size_t first_triangle = mesh.triangles.size();
  RevolvedGrid grid;
  grid.segments = segments;
  const int n = static_cast<int>(closed_profile.size());
  grid.rings.resize(n);
  grid.poles.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < segments; ++j) {
      grid.rings[i].push_back(
          mesh.AddVertex(PointOf(frame, closed_profile[i].s, closed_profile[i].r, j, segments)));
    }
  }
  for (int i = 0; i < n; ++i) {
    const int in = (i + 1) % n;
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      mesh.AddQuad(grid.rings[i][j], grid.rings[i][jn], grid.rings[in][jn], grid.rings[in][j]);
    }
  }
  OrientOutward(mesh, first_triangle);
  return grid;
}

void AddLoft(AssetMesh& mesh, const std::vector<std::vector<Eigen::Vector3d>>& sections) {
  const std::size_t first_triangle = mesh.triangles.size();
  const int count = static_cast<int>(sections.front().size());
  std::vector<std::vector<int>> index(sections.size());
  for (std::size_t k = 0; k < sections.size(); ++k) {
    for (const auto& p : sections[k]) index[k].push_back(mesh.AddVertex(p));
  }
  for (std::size_t k = 0; k + 1 < sections.size(); ++k) {
    for (int j = 0; j < count; ++j) {
      const int jn = (j + 1) % count;
      mesh.AddQuad(index[k][j], index[k][jn], index[k + 1][jn], index[k + 1][j]);
    }
  }
  // End caps: fans from the centroid, wound opposite to each other.
  for (int end = 0; end < 2; ++end) {
    const std::size_t k = end == 0 ? 0 : sections.size() - 1;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : sections[k]) centroid += p;
    const int c = mesh.AddVertex(centroid / count);
    for (int j = 0; j < count; ++j) {
      const int jn = (j + 1) % count;
      if (end == 0) {
        mesh.AddTriangle(c, index[k][jn], index[k][j]);
      } else {
        mesh.AddTriangle(c, index[k][j], index[k][jn]);
      }
    }
  }
  OrientOutward(mesh, first_triangle);
}

double PolygonBoundaryHeight(double radius, int segments, double y, bool upper) {
  double best =
      upper ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (int j = 0; j < segments; ++j) {
    const double t0 = 2.0 * kPi * j / segments;
    const double t1 = 2.0 * kPi * (j + 1) / segments;
    const double y0 = radius * std::cos(t0), z0 = radius * std::sin(t0);
    const double y1 = radius * std::cos(t1), z1 = radius * std::sin(t1);
    if (y < std::min(y0, y1) || y > std::max(y0, y1) || y0 == y1) continue;
    const double z = z0 + (y - y0) * (z1 - z0) / (y1 - y0);
    best = upper ? std::max(best, z) : std::min(best, z);
  }
  return best;
}

std::vector<double> FillStations(std::vector<double> keys, double max_spacing) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<double> stations;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    stations.push_back(keys[k]);
    if (k + 1 == keys.size()) break;
    const double gap = keys[k + 1] - keys[k];
    const int pieces = static_cast<int>(std::ceil(gap / max_spacing - 1e-9));
    for (int p = 1; p < pieces; ++p) stations.push_back(keys[k] + gap * p / pieces);
  }
  return stations;
}

}  // namespace avalon
