#include "render/collision_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btStridingMeshInterface.h>
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>

namespace avalon {
namespace {

using Edge = std::pair<Eigen::Vector3f, Eigen::Vector3f>;

Eigen::Vector3f ToF(const btVector3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

// A bar of square section 2r along a–b: 8 vertices, 8 side triangles (ends open; too small to
// see). Flat normals along the section's axes.
void AppendBar(MeshData* mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  const Eigen::Vector3f d = b - a;
  const float length = d.norm();
  if (!(length > 1e-6f)) return;
  const Eigen::Vector3f axis = d / length;
  const Eigen::Vector3f u = axis.unitOrthogonal();
  const Eigen::Vector3f v = axis.cross(u);
  const Eigen::Vector3f corners[4] = {r * (u + v), r * (v - u), -r * (u + v), r * (u - v)};
  const Eigen::Vector3f normals[4] = {u, v, -u, -v};
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3f& c0 = corners[side];
    const Eigen::Vector3f& c1 = corners[(side + 1) % 4];
    const Eigen::Vector3f n = (normals[side] + normals[(side + 1) % 4]).normalized();
    const auto base = std::uint32_t(mesh->positions.size());
    for (const Eigen::Vector3f& p : {Eigen::Vector3f(a + c0), Eigen::Vector3f(a + c1),
                                     Eigen::Vector3f(b + c1), Eigen::Vector3f(b + c0)}) {
      mesh->positions.push_back(p);
      mesh->normals.push_back(n);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(base + i);
  }
}

void HullEdges(const btConvexHullShape& hull, const btTransform& X, std::vector<Edge>* edges) {
  btConvexHullComputer computer;
  computer.compute(&hull.getUnscaledPoints()->getX(), sizeof(btVector3), hull.getNumPoints(), 0, 0);
  for (int i = 0; i < computer.edges.size(); ++i) {
    const btConvexHullComputer::Edge& e = computer.edges[i];
    const int from = e.getSourceVertex(), to = e.getTargetVertex();
    if (from < to) {  // each edge appears twice, once each way
      edges->emplace_back(ToF(X(computer.vertices[from])), ToF(X(computer.vertices[to])));
    }
  }
}

// Each triangle's edges of a striding mesh, a shared edge once (by its vertex indices).
class TriangleEdges : public btInternalTriangleIndexCallback {
 public:
  TriangleEdges(const btTransform& X, std::vector<Edge>* edges) : X_(X), edges_(edges) {}
  void internalProcessTriangleIndex(btVector3* triangle, int, int) override {
    for (int k = 0; k < 3; ++k) {
      const btVector3& a = triangle[k];
      const btVector3& b = triangle[(k + 1) % 3];
      const Key key = Order(Point(a), Point(b));
      if (seen_.insert(key).second) edges_->emplace_back(ToF(X_(a)), ToF(X_(b)));
    }
  }

 private:
  using P = std::array<float, 3>;
  using Key = std::pair<P, P>;
  static P Point(const btVector3& v) { return {float(v.x()), float(v.y()), float(v.z())}; }
  static Key Order(const P& a, const P& b) { return a < b ? Key(a, b) : Key(b, a); }
  btTransform X_;
  std::vector<Edge>* edges_;
  std::set<Key> seen_;
};

void ShapeEdges(const btCollisionShape& shape, const btTransform& X, std::vector<Edge>* edges) {
  if (const auto* compound = dynamic_cast<const btCompoundShape*>(&shape)) {
    for (int i = 0; i < compound->getNumChildShapes(); ++i) {
      ShapeEdges(*compound->getChildShape(i), X * compound->getChildTransform(i), edges);
    }
  } else if (const auto* hull = dynamic_cast<const btConvexHullShape*>(&shape)) {
    HullEdges(*hull, X, edges);
  } else if (const auto* bvh = dynamic_cast<const btBvhTriangleMeshShape*>(&shape)) {
    TriangleEdges callback(X, edges);
    const btVector3 big(btScalar(1e30), btScalar(1e30), btScalar(1e30));
    bvh->getMeshInterface()->InternalProcessAllTriangles(&callback, -big, big);
  }
}

}  // namespace

MeshData CollisionWireMesh(const btCollisionShape& shape, float edge_radius) {
  std::vector<Edge> edges;
  ShapeEdges(shape, btTransform::getIdentity(), &edges);
  MeshData mesh;
  mesh.positions.reserve(16 * edges.size());
  mesh.normals.reserve(16 * edges.size());
  mesh.indices.reserve(24 * edges.size());
  for (const Edge& e : edges) AppendBar(&mesh, e.first, e.second, edge_radius);
  return mesh;
}

CollisionOverlay::CollisionOverlay(RenderScene* scene,
                                   const std::vector<const btCollisionObject*>& bodies,
                                   const CollisionOverlaySettings& settings)
    : settings_(settings), bodies_(bodies) {
  // Glowing, so the wireframe reads in the dark water: the DSRV green, everything else amber.
  Material dsrv_colour, other_colour, contact_colour;
  dsrv_colour.albedo = {0.2f, 1.0f, 0.3f};
  other_colour.albedo = {1.0f, 0.65f, 0.1f};
  contact_colour.albedo = {1.0f, 0.1f, 0.9f};
  for (Material* m : {&dsrv_colour, &other_colour, &contact_colour}) {
    m->emissive = 1.5f;
    m->specular = 0.0f;
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const MeshId mesh =
        scene->AddMesh(CollisionWireMesh(*bodies_[i]->getCollisionShape(), settings_.edge_radius));
    wires_.push_back(scene->AddObject(mesh, i == 0 ? dsrv_colour : other_colour));
    scene->SetVisible(wires_.back(), false);
  }
  const float s = settings_.marker_size;
  const MeshId marker = scene->AddMesh(MakeBox(Eigen::Vector3f(s, s, s)));
  for (std::size_t i = 0; i < settings_.max_contacts; ++i) {
    markers_.push_back(scene->AddObject(marker, contact_colour));
    scene->SetVisible(markers_.back(), false);
  }
}

void CollisionOverlay::Update(RenderScene* scene, const btCollisionWorld& world, bool visible) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const btTransform& X = bodies_[i]->getWorldTransform();
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) X_WB.linear()(r, c) = double(X.getBasis()[r][c]);
      X_WB.translation()[r] = double(X.getOrigin()[r]);
    }
    scene->SetPose(wires_[i], X_WB);
    scene->SetVisible(wires_[i], visible);
  }
  contacts_drawn_ = 0;
  if (visible) {
    const btDispatcher* d = world.getDispatcher();
    auto ours = [&](const btCollisionObject* o) {
      return std::find(bodies_.begin(), bodies_.end(), o) != bodies_.end();
    };
    for (int i = 0; i < d->getNumManifolds(); ++i) {
      const btPersistentManifold* pm = const_cast<btDispatcher*>(d)->getManifoldByIndexInternal(i);
      if (!ours(pm->getBody0()) || !ours(pm->getBody1())) continue;
      for (int j = 0; j < pm->getNumContacts() && contacts_drawn_ < markers_.size(); ++j) {
        const btManifoldPoint& pt = pm->getContactPoint(j);
        if (pt.getDistance() > btScalar(settings_.contact_distance)) continue;
        const btVector3 p = 0.5 * (pt.getPositionWorldOnA() + pt.getPositionWorldOnB());
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = Eigen::Vector3d(double(p.x()), double(p.y()), double(p.z()));
        scene->SetPose(markers_[contacts_drawn_], X);
        scene->SetVisible(markers_[contacts_drawn_], true);
        ++contacts_drawn_;
      }
    }
  }
  for (std::size_t i = contacts_drawn_; i < markers_.size(); ++i) {
    scene->SetVisible(markers_[i], false);
  }
}

}  // namespace avalon
