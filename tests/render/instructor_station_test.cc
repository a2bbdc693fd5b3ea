// The instructor station draws every Ghost it hears: a thousand remote entities in one frame,
// in the docking demo's underwater look and in the station's tactical view.
#include <gtest/gtest.h>

#include <cstdlib>

#include "demo_scene.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "support/ghost_fleet.h"

namespace avalon {
namespace {

// NED axes in the demo's world (x east, y north, z up), as the demo maps them.
const Eigen::Matrix3d kR_WN = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();

// Draws 1,000 Ghosts (40 × 25 vehicles 6 m apart, 40 m above the submarine, clear of the
// tower) seen from above in the given style and camera fog, and checks that all 998 markers are
// drawn in one instanced draw and that each changes the picture where its vehicle is.
void ExpectEachOfAThousandGhostsDrawn(ShadingStyle style, double fog_scale) {
  constexpr int kWidth = 640, kHeight = 360, kCount = 1000;
  const Eigen::Isometry3d X_W_submarine = DefaultSubmarinePose();
  DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes",
                  -X_W_submarine.translation().z() + 6.0, X_W_submarine);
  const Eigen::Vector3d centre_W = X_W_submarine.translation() + Eigen::Vector3d(0, 0, 40);
  std::vector<RemoteEntity> fleet =
      testing::GhostFleet(kCount, 40, 6.0, kR_WN.transpose() * centre_W);
  // The first DSRV and submarine are drawn as the full models: out of this picture, 400 m east.
  for (int i : {0, 1}) fleet[std::size_t(i)].position_ned.y() += 400;
  CameraPose camera;
  camera.target_W = centre_W;
  camera.eye_W = centre_W + Eigen::Vector3d(0, 0, 170);
  camera.up_W = Eigen::Vector3d::UnitY();
  camera.fog_scale = fog_scale;
  DrawOptions options;
  options.style = style;

  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader());
  Frame without, with;
  ASSERT_EQ(scene.PlaceRemote({fleet[0], fleet[1]}, kR_WN), 2);
  renderer.Draw(scene.scene(), camera, options, kWidth, kHeight);
  context.ReadFrame(&without);
  ASSERT_EQ(scene.PlaceRemote(fleet, kR_WN), kCount);
  renderer.Draw(scene.scene(), camera, options, kWidth, kHeight);
  context.ReadFrame(&with);
  // All 998 markers in view are drawn, in one instanced draw.
  EXPECT_EQ(renderer.last_draw().instances, kCount - 2);

  // Each marker changes the picture where its vehicle is.
  const Eigen::Matrix4f view_projection =
      ProjectionMatrix(camera, double(kWidth) / kHeight) * ViewMatrix(camera);
  int seen = 0;
  for (std::size_t i = 2; i < fleet.size(); ++i) {
    const Eigen::Vector3f p_W = (kR_WN * fleet[i].position_ned).cast<float>();
    const Eigen::Vector4f clip = view_projection * p_W.homogeneous();
    const int x = int((clip.x() / clip.w() + 1) * 0.5f * kWidth);
    const int y = int((1 - clip.y() / clip.w()) * 0.5f * kHeight);
    ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight) << "vehicle " << i << " off screen";
    const std::size_t k = 4 * (std::size_t(y) * kWidth + std::size_t(x));
    int difference = 0;
    for (int c = 0; c < 3; ++c)
      difference += std::abs(int(with.rgba[k + c]) - int(without.rgba[k + c]));
    if (difference > 24) ++seen;
  }
  EXPECT_EQ(seen, kCount - 2);
}

TEST(InstructorStation, DrawsEachOfAThousandGhosts) {
  // The markers' own contrast, not the water's, is under test: no fog.
  ExpectEachOfAThousandGhostsDrawn(ShadingStyle::kUnderwater, 0.0);
}

TEST(InstructorStation, TacticalViewDrawsEachOfAThousandGhostsAtFullFog) {
  // The station's own view has no fog: every Ghost reads even 170 m away through the water,
  // where the underwater look shows only water.
  ExpectEachOfAThousandGhostsDrawn(ShadingStyle::kTactical, 1.0);
}

// The panel's rows come from the listener, one per entity heard, in its order; each row's Ghost
// error is that entity's own, the distance of its displayed pose from its dead reckoning.
TEST(InstructorStation, PanelHasARowPerEntityHeardWithItsOwnGhostError) {
  DisListener listener = DisListener::WithoutSocket(DisListenerSettings{});
  const std::vector<RemoteEntity> fleet = testing::GhostFleet(3, 3, 10.0, Eigen::Vector3d::Zero());
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();
  for (const RemoteEntity& e : fleet) testing::HearEntity(&listener, e, still, 1.0);
  // The third entity's next update puts it 2 m further north: the display blends that in.
  RemoteEntity moved = fleet[2];
  moved.position_ned.x() += 2.0;
  testing::HearEntity(&listener, moved, still, 2.0);
  listener.Poll(2.0);
  InstrumentPanel panel;
  FillInstructorPanel(listener, 2.0, &panel);
  EXPECT_TRUE(panel.instructor_station);
  ASSERT_EQ(panel.remote_entities.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(panel.remote_entities[i].marking, std::string(fleet[i].Marking()));
    const Ghost& ghost = listener.ghost(i);
    EXPECT_NEAR(panel.remote_entities[i].ghost_error,
                (ghost.Pose(2.0).location_E - ghost.RawPose(2.0).location_E).norm(), 1e-6);
  }
  EXPECT_NEAR(panel.remote_entities[2].ghost_error, 2.0, 1e-3);  // just corrected: all of it
  EXPECT_NEAR(panel.remote_entities[0].ghost_error, 0.0, 1e-9);
  EXPECT_NEAR(panel.remote_entities[2].since_heard, 0.0, 1e-12);
  EXPECT_NEAR(panel.remote_entities[0].since_heard, 1.0, 1e-12);
  // Refilled in place every frame: the rows and their text keep their storage.
  const RemoteEntityRow* rows = panel.remote_entities.data();
  const char* type = panel.remote_entities[1].entity_type.data();
  listener.Poll(2.1);
  FillInstructorPanel(listener, 2.1, &panel);
  EXPECT_EQ(panel.remote_entities.data(), rows);
  EXPECT_EQ(panel.remote_entities[1].entity_type.data(), type);
  EXPECT_LT(panel.remote_entities[2].ghost_error, 2.0);  // being blended in
}

}  // namespace
}  // namespace avalon
