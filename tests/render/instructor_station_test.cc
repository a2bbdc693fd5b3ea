// The instructor station draws every Ghost it hears: a thousand remote entities in one frame.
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

TEST(InstructorStation, DrawsEachOfAThousandGhosts) {
  constexpr int kWidth = 640, kHeight = 360, kCount = 1000;
  const Eigen::Isometry3d X_W_submarine = DefaultSubmarinePose();
  DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes",
                  -X_W_submarine.translation().z() + 6.0, X_W_submarine);
  // 40 × 25 vehicles 6 m apart, 40 m above the submarine (clear of the tower), seen from above.
  const Eigen::Vector3d centre_W = X_W_submarine.translation() + Eigen::Vector3d(0, 0, 40);
  std::vector<RemoteEntity> fleet =
      testing::GhostFleet(kCount, 40, 6.0, kR_WN.transpose() * centre_W);
  // The first DSRV and submarine are drawn as the full models: out of this picture, 400 m east.
  for (int i : {0, 1}) fleet[std::size_t(i)].position_ned.y() += 400;
  CameraPose camera;
  camera.target_W = centre_W;
  camera.eye_W = centre_W + Eigen::Vector3d(0, 0, 170);
  camera.up_W = Eigen::Vector3d::UnitY();
  camera.fog_scale = 0;  // the markers' own contrast, not the water's, is under test

  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader());
  Frame without, with;
  ASSERT_EQ(scene.PlaceRemote({fleet[0], fleet[1]}, kR_WN), 2);
  renderer.Draw(scene.scene(), camera, DrawOptions{}, kWidth, kHeight);
  context.ReadFrame(&without);
  ASSERT_EQ(scene.PlaceRemote(fleet, kR_WN), kCount);
  renderer.Draw(scene.scene(), camera, DrawOptions{}, kWidth, kHeight);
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

}  // namespace
}  // namespace avalon
