// The collision overlay (demo/render/collision_overlay.h, issue 12 item 6): the render meshes and
// the physics shapes agree where features.toml says they meet (the aft seat's face and the
// skirt's rim) and in extent, and the overlay draws: pixels change where the hulls are, and only
// there.
#include "render/collision_overlay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "demo_scene.h"
#include "demo_session.h"
#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/frame.h"
#include "render/offscreen.h"
#include "render/renderer.h"

namespace avalon {
namespace {

const std::string kAssets = AVALON_ASSETS_DIR;

// The aligned approach 1 s in, the DSRV above the aft seat's approach path.
struct Fixture {
  DemoSession session{LoadScenario(kAssets + "/scenarios/aligned_approach.toml")};
  DemoScene scene{kAssets + "/meshes", session.runner().scenario().seabed_depth,
                  session.SubmarineMeshPose()};
  Fixture() {
    session.AdvanceTo(1.0);
    scene.Place(session.DsrvMeshPose(), session.SubmarineMeshPose());
  }
  std::vector<const btCollisionObject*> bodies() const {
    return {session.runner().dsrv_body(), session.runner().submarine_body()};
  }
};

Eigen::AlignedBox3d RenderBounds(const RenderScene& scene, ObjectId id) {
  const RenderObject& o = scene.object(id);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : scene.meshes()[o.mesh].positions) {
    box.extend(o.X_WO * (o.scale.cwiseProduct(p.cast<double>())));
  }
  return box;
}

Eigen::AlignedBox3d WireBounds(const RenderScene& scene, ObjectId id) {
  return RenderBounds(scene, id);
}

TEST(CollisionOverlay, RenderAndPhysicsMeshesAgree) {
  Fixture f;
  const ScenarioRunner& runner = f.session.runner();
  // features.toml's aft seat face: the renderer's constant in the submarine's mesh frame, and the
  // physics' seat face measured from the submarine mesh, both in W (1 mm: the mesh is written to
  // 0.1 mm).
  EXPECT_LT((AftSeatCentre(f.session.SubmarineMeshPose()) - runner.seat_center_W()).norm(), 1e-3);
  // The skirt's rim centre: the renderer's, and the scenario's rim in the DSRV's SNAME frame.
  const Eigen::Vector3d rim_render = f.session.DsrvMeshPose() * Eigen::Vector3d(0, 0, kSkirtRimZ);
  const Eigen::Vector3d rim_physics =
      runner.dsrv_state().PointWorld(runner.scenario().dsrv.rim_center);
  EXPECT_LT((rim_render - rim_physics).norm(), 1e-3);
  // In extent: the drawn meshes and the overlay's wireframes of the collision shapes (at the
  // Bullet transforms) span the same boxes. The render meshes are separate, more detailed files
  // (lamps, propeller, hatch details) and the hulls are shrunk by their collision margin: 0.15 m.
  CollisionOverlay overlay(&f.scene.scene(), f.bodies());
  overlay.Update(&f.scene.scene(), runner.world(), true);
  const ObjectId drawn[2] = {f.scene.ids().dsrv, f.scene.ids().submarine};
  for (int i = 0; i < 2; ++i) {
    const Eigen::AlignedBox3d render = RenderBounds(f.scene.scene(), drawn[i]);
    const Eigen::AlignedBox3d physics = WireBounds(f.scene.scene(), overlay.wire(i));
    EXPECT_LT((render.min() - physics.min()).cwiseAbs().maxCoeff(), 0.15)
        << i << ": " << render.min().transpose() << " vs " << physics.min().transpose();
    EXPECT_LT((render.max() - physics.max()).cwiseAbs().maxCoeff(), 0.15)
        << i << ": " << render.max().transpose() << " vs " << physics.max().transpose();
  }
}

TEST(CollisionOverlay, DrawsTheHullsWhereTheyAreAndTheContactsWhenTouching) {
  Fixture f;
  CollisionOverlay overlay(&f.scene.scene(), f.bodies());
  constexpr int kWidth = 320, kHeight = 180;
  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader());
  // Abeam of the DSRV, 15 m off, looking at it.
  CameraPose camera;
  const Eigen::Vector3d dsrv_W = f.session.DsrvMeshPose().translation();
  camera.target_W = dsrv_W;
  camera.eye_W = dsrv_W + Eigen::Vector3d(0, -15, 2);
  DrawOptions options;
  // visible: the overlay shown with only wireframe `only` (0 DSRV, 1 submarine) left visible.
  auto render = [&](bool visible, int only) {
    overlay.Update(&f.scene.scene(), f.session.runner().world(), visible);
    if (visible) f.scene.scene().SetVisible(overlay.wire(1 - only), false);
    renderer.Draw(f.scene.scene(), camera, options, kWidth, kHeight);
    Frame frame;
    context.ReadFrame(&frame);
    return frame;
  };
  const Frame plain = render(false, 0);
  for (int only = 0; only < 2; ++only) {
    const Frame shown = render(true, only);
    // Where this collision shape appears: its wireframe's bounds projected, 2 px of margin (the
    // whole picture for the submarine, whose box reaches behind the camera).
    const Eigen::AlignedBox3d box = WireBounds(f.scene.scene(), overlay.wire(only));
    Eigen::AlignedBox2d screen(Eigen::Vector2d(0, 0), Eigen::Vector2d(kWidth, kHeight));
    if (only == 0) {
      screen.setEmpty();
      for (int corner = 0; corner < 8; ++corner) {
        Eigen::Vector2d ndc;
        ASSERT_TRUE(ProjectToNdc(camera, double(kWidth) / kHeight,
                                 box.corner(Eigen::AlignedBox3d::CornerType(corner)), &ndc));
        screen.extend(Eigen::Vector2d((ndc.x() + 1) / 2 * kWidth, (1 - ndc.y()) / 2 * kHeight));
      }
    }
    screen.min() -= Eigen::Vector2d(2, 2);
    screen.max() += Eigen::Vector2d(2, 2);
    int changed = 0, inside = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const std::uint8_t* a = plain.Pixel(x, y);
        const std::uint8_t* b = shown.Pixel(x, y);
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
        if (d > 24) {
          ++changed;
          inside += screen.contains(Eigen::Vector2d(x + 0.5, y + 0.5));
        }
      }
    }
    // The wireframe shows, and every pixel it changes lies where its shape projects. Measured:
    // the DSRV's 2.4 % of the picture, the submarine's (far below, edge-on) 0.45 %; half of each.
    EXPECT_GT(changed, kWidth * kHeight / (only == 0 ? 80 : 400)) << only;
    EXPECT_EQ(inside, changed) << only;
  }
  const Frame hidden = render(false, 0);
  EXPECT_EQ(plain.rgba, hidden.rgba);       // hiding it again leaves the picture as it was
  EXPECT_EQ(overlay.contacts_drawn(), 0u);  // free in the water, 1 s in

  // Touching down on the seat: the live contact points are drawn.
  f.session.AdvanceTo(90.0);
  overlay.Update(&f.scene.scene(), f.session.runner().world(), true);
  EXPECT_GT(overlay.contacts_drawn(), 0u);
  EXPECT_GE(overlay.contacts_drawn(), std::size_t(f.session.runner().rim_contact_points()));
}

TEST(CollisionOverlay, WireMeshHasABarPerHullEdge) {
  // A cube's hull: 8 corners, 12 edges (btConvexHullComputer merges the coplanar faces), each a
  // bar of 4 sides × 2 triangles.
  btConvexHullShape cube;
  for (int i = 0; i < 8; ++i) {
    cube.addPoint(btVector3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1), false);
  }
  cube.recalcLocalAabb();
  const MeshData wire = CollisionWireMesh(cube, 0.01f);
  EXPECT_EQ(wire.TriangleCount(), 12u * 8u);
  for (const Eigen::Vector3f& p : wire.positions) EXPECT_LE(p.cwiseAbs().maxCoeff(), 1.0f + 0.02f);
  // The plane of a seabed is not a hull: nothing to draw.
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
  EXPECT_EQ(CollisionWireMesh(plane, 0.01f).TriangleCount(), 0u);
}

}  // namespace
}  // namespace avalon
