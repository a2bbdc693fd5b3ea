// The collision overlay: what the physics collides with, drawn over the picture. Each Bullet body's
// collision shape (the DSRV's convex pieces, the submarine's convex shells or its BVH triangle
// mesh) as a wireframe of thin glowing bars along its edges, and the live contact points of the
// last substep as small glowing markers (issue 12 item 6). Built once from the bodies; each frame
// only the poses and the contact markers are updated. The shapes are drawn in the bodies' own
// frames at their Bullet world transforms, so the overlay shows exactly what collides.
//
// World frame W: the Bullet world's (the demo's render world is the same frame).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "render/scene.h"

class btCollisionObject;
class btCollisionShape;
class btCollisionWorld;

namespace avalon {

struct CollisionOverlaySettings {
  float edge_radius = 0.03f;      ///< half-width of a wireframe bar [m], > 0
  float marker_size = 0.12f;      ///< half-size of a contact marker [m], > 0
  std::size_t max_contacts = 64;  ///< contact markers in the pool (more points are not drawn)
  /// A manifold point closer than this is drawn as a contact [m] (the docking world's own bound).
  float contact_distance = 0.01f;
};

/// Wireframe bars along every edge of a collision shape, in the shape's frame [m]: a convex hull
/// (btConvexHullShape, its hull's edges), a compound (each child at its transform), a triangle
/// mesh (btBvhTriangleMeshShape, each triangle's edges; shared edges drawn once). Other shapes
/// (the seabed's plane, primitives) give an empty mesh.
MeshData CollisionWireMesh(const btCollisionShape& shape, float edge_radius);

class CollisionOverlay {
 public:
  /// Adds a wireframe object per body and the contact marker pool to the scene, all hidden.
  CollisionOverlay(RenderScene* scene, const std::vector<const btCollisionObject*>& bodies,
                   const CollisionOverlaySettings& settings = {});

  /// Shows (or hides) the overlay: the wireframes at the bodies' current Bullet transforms, a
  /// marker at each contact point of the world's manifolds between any two of the bodies (on
  /// both bodies' surfaces, their midpoint). Never throws.
  void Update(RenderScene* scene, const btCollisionWorld& world, bool visible);

  /// Contact markers shown by the last Update.
  std::size_t contacts_drawn() const { return contacts_drawn_; }
  /// The wireframe object of body i (in the constructor's order).
  ObjectId wire(std::size_t i) const { return wires_.at(i); }

 private:
  CollisionOverlaySettings settings_;
  std::vector<const btCollisionObject*> bodies_;
  std::vector<ObjectId> wires_;
  std::vector<ObjectId> markers_;
  std::size_t contacts_drawn_ = 0;
};

}  // namespace avalon
