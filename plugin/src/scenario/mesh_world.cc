#include "avalon/scenario/mesh_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <LinearMath/btConvexHullComputer.h>

#include "avalon/frames.h"
#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/mesh_parts.h"

namespace avalon {

DockingShapes::DockingShapes() = default;
DockingShapes::~DockingShapes() {
  // Shapes before the data they point into.
  dsrv.reset();
  submarine.reset();
  owned.clear();
}
DockingShapes::DockingShapes(DockingShapes&&) noexcept = default;
DockingShapes& DockingShapes::operator=(DockingShapes&&) noexcept = default;

namespace {

// The convex hull of the points, shrunk by the margin and the margin put back, so the surface
// Bullet collides with is the points' hull (rounded at the edges by the margin).
std::unique_ptr<btConvexHullShape> Hull(const std::vector<Vector3>& points,
                                        const MeshWorldSettings& settings) {
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const Vector3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  const double shrunk = computer.compute(coords.data(), 3 * sizeof(double), int(points.size()),
                                         settings.margin, 0.25);
  if (shrunk < 0 || computer.vertices.size() < 4) {
    throw std::invalid_argument("a mesh part is too thin or flat for a convex collision piece");
  }
  auto hull = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < computer.vertices.size(); ++i) hull->addPoint(computer.vertices[i], false);
  hull->recalcLocalAabb();
  hull->setMargin(btScalar(shrunk));
  if (settings.polyhedral) hull->initializePolyhedralFeatures();
  return hull;
}

int NearestShell(const std::vector<TriangleMesh>& shells, const Vector3& p, int skip) {
  int best = -1;
  double best_d = 1e300;
  for (int i = 0; i < int(shells.size()); ++i) {
    if (i == skip) continue;
    const Vector3 c = 0.5 * (shells[i].BoundsMin() + shells[i].BoundsMax());
    const double d = (c - p).norm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

int LargestShell(const std::vector<TriangleMesh>& shells) {
  int best = 0;
  double best_v = -1;
  for (int i = 0; i < int(shells.size()); ++i) {
    const double v = ComputeSolidProperties(shells[i]).volume;
    if (v > best_v) best_v = v, best = i;
  }
  return best;
}

// Whether p lies within the shell's bounding box grown by kPartTolerance.
bool Holds(const TriangleMesh& shell, const Vector3& p) {
  const Vector3 margin = Vector3::Constant(kPartTolerance);
  return (p.array() >= (shell.BoundsMin() - margin).array()).all() &&
         (p.array() <= (shell.BoundsMax() + margin).array()).all();
}

std::string Point(const Vector3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return text;
}

}  // namespace

DockingShapes BuildDockingShapes(const TriangleMesh& dsrv_S, const Matrix3& R_BS,
                                 const Vector3& cg_S, const Vector3& rim_center_S,
                                 const Vector3& rim_axis_S, const TriangleMesh& submarine_S,
                                 const std::vector<Vector3>& seat_centers_S,
                                 const MeshWorldSettings& settings) {
  if (settings.skirt_sectors < 3) throw std::invalid_argument("skirt_sectors must be >= 3");
  DockingShapes out;
  // DSRV: hull, skirt (the shell nearest the rim centre), and every other shell as one hull.
  const std::vector<TriangleMesh> shells = SplitShells(dsrv_S);
  const int hull = LargestShell(shells);
  const int skirt = shells.size() < 2 ? -1 : NearestShell(shells, rim_center_S, hull);
  if (skirt < 0 || !Holds(shells[skirt], rim_center_S)) {
    throw MissingMeshPart(MissingMeshPart::Mesh::kDsrv,
                          "the DSRV mesh has no skirt: no closed shell but the hull's holds the "
                          "rim centre " +
                              Point(rim_center_S) + " (S, from O)");
  }
  auto to_B = [&](const Vector3& p_S) { return Vector3(R_BS * (p_S - cg_S)); };
  auto in_B = [&](const std::vector<Vector3>& pts) {
    std::vector<Vector3> b;
    b.reserve(pts.size());
    for (const Vector3& p : pts) b.push_back(to_B(p));
    return b;
  };
  out.dsrv = std::make_unique<btCompoundShape>(true, int(shells.size()) + settings.skirt_sectors);
  auto add_dsrv = [&](std::unique_ptr<btConvexHullShape> piece) {
    out.dsrv->addChildShape(btTransform::getIdentity(), piece.get());
    out.owned.push_back(std::move(piece));
  };
  out.dsrv_hull_child = 0;
  add_dsrv(Hull(in_B(shells[hull].vertices), settings));
  // Rim geometry from the skirt shell: its face is the plane through its farthest points
  // along the axis; the radii are those of the face's vertices.
  const Vector3 axis = rim_axis_S.normalized();
  const TriangleMesh& ring = shells[skirt];
  double reach = -1e300;
  for (const Vector3& v : ring.vertices) reach = std::max(reach, (v - rim_center_S).dot(axis));
  double r_in = 1e300, r_out = 0;
  for (const Vector3& v : ring.vertices) {
    const Vector3 d = v - rim_center_S;
    if (std::abs(d.dot(axis) - reach) > 1e-6) continue;
    const double r = (d - d.dot(axis) * axis).norm();
    r_in = std::min(r_in, r);
    r_out = std::max(r_out, r);
  }
  out.rim.center_S = rim_center_S + reach * axis;
  out.rim.axis_S = axis;
  out.rim.inner_radius = r_in;
  out.rim.outer_radius = r_out;
  out.dsrv_skirt_first = out.dsrv->getNumChildShapes();
  for (const auto& piece : RingSectorPieces(ring, rim_center_S, axis, settings.skirt_sectors)) {
    add_dsrv(Hull(in_B(piece), settings));
  }
  out.dsrv_skirt_count = out.dsrv->getNumChildShapes() - out.dsrv_skirt_first;
  for (int i = 0; i < int(shells.size()); ++i) {
    if (i != hull && i != skirt) add_dsrv(Hull(in_B(shells[i].vertices), settings));
  }

  // Submarine: every shell convex; seats are the shells nearest the seat centres.
  const std::vector<TriangleMesh> sub_shells = SplitShells(submarine_S);
  const int sub_hull = LargestShell(sub_shells);
  out.submarine_hull_points = sub_shells.at(sub_hull).vertices;
  std::vector<bool> is_seat(sub_shells.size(), false);
  for (const Vector3& c : seat_centers_S) {
    const int s = NearestShell(sub_shells, c, sub_hull);
    if (s < 0 || !Holds(sub_shells[s], c)) {
      throw MissingMeshPart(MissingMeshPart::Mesh::kSubmarine,
                            "the submarine mesh has no seat: no closed shell but the hull's holds "
                            "the seat centre " +
                                Point(c) + " (S, from O)");
    }
    is_seat[s] = true;
    double up = -1e300;
    for (const Vector3& v : sub_shells[s].vertices) up = std::max(up, c.z() - v.z());
    out.seat_faces_S.push_back(c - Vector3(0, 0, up));
  }
  auto compound = std::make_unique<btCompoundShape>(true, int(sub_shells.size()));
  for (size_t i = 0; i < sub_shells.size(); ++i) {
    std::unique_ptr<btConvexHullShape> piece = Hull(sub_shells[i].vertices, settings);
    compound->addChildShape(btTransform::getIdentity(), piece.get());
    if (!is_seat[i]) out.submarine_clearance.push_back(piece.get());
    out.owned.push_back(std::move(piece));
  }
  if (settings.submarine_bvh) {
    for (const Vector3& v : submarine_S.vertices) {
      out.bvh_vertices.insert(out.bvh_vertices.end(),
                              {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())});
    }
    for (const auto& t : submarine_S.triangles) {
      out.bvh_indices.insert(out.bvh_indices.end(), {t[0], t[1], t[2]});
    }
    out.bvh_interface = std::make_unique<btTriangleIndexVertexArray>(
        int(submarine_S.triangles.size()), out.bvh_indices.data(), 3 * sizeof(int),
        int(submarine_S.vertices.size()), out.bvh_vertices.data(), 3 * sizeof(btScalar));
    out.submarine = std::make_unique<btBvhTriangleMeshShape>(out.bvh_interface.get(), true);
    out.owned.push_back(std::move(compound));  // its pieces still give the clearance
  } else {
    out.submarine_pieces = compound->getNumChildShapes();
    out.submarine = std::move(compound);
  }
  return out;
}

}  // namespace avalon
