// Golden-image tests of the renderer under OSMesa (llvmpipe), compared perceptually, plus
// image-space invariants with oracles from optics (fog, floodlights) and geometry (world up).
//
// Regenerate the golden PNGs after an intended change of look (then look at them before
// committing):  AVALON_UPDATE_GOLDEN=1 ./render_golden_test   (writes tests/render/golden/*.png)
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "image_compare.h"
#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/image_io.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "render/skirt_camera.h"

namespace avalon {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
// Downsampling by 4 forgives edge rasterisation and llvmpipe's float differences; the thresholds
// (on 0..255 values) are tight because the deep-water picture is dark and low in contrast, so
// they still catch a moved vehicle or another view (RenderGolden.MetricTellsViewsApart and
// RenderGolden.MetricNoticesTheDsrvMoved show that they fail then).
constexpr int kFactor = 4;
constexpr double kMaxMean = 1.2;
constexpr double kMaxP99 = 10.0;
constexpr double kMaxMax = 16.0;
constexpr double kMinSsim = 0.97;

bool Differs(const testing::ImageDifference& d) {
  return d.mean > kMaxMean || d.p99 > kMaxP99 || d.max > kMaxMax || d.ssim < kMinSsim;
}

std::string GoldenPath(const std::string& name) {
  return std::string(AVALON_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = new OffscreenContext(kWidth, kHeight);
    renderer_ = new Renderer(OffscreenContext::Loader());
    overlay_ = new Overlay(OffscreenContext::Loader());
  }
  static void TearDownTestSuite() {
    delete overlay_;
    delete renderer_;
    delete context_;
  }

  void SetUp() override {
    // Primitive shapes only: the golden images must not change when the asset meshes do.
    DockingSceneSettings settings;
    ids_ = BuildDockingScene(&scene_, settings);
    targets_.X_W_dsrv = scene_.object(ids_.dsrv).X_WO;
    targets_.X_W_submarine = scene_.object(ids_.submarine).X_WO;
    targets_.up_W = scene_.up_W();
    options_.look.marine_snow = 0;  // keeps the invariant tests about one effect at a time
  }

  Frame Render(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
               const InstrumentPanel* panel = nullptr) {
    renderer_->Draw(scene, camera, options, kWidth, kHeight);
    if (panel != nullptr) {
      // A small UI scale: at 1.0 the panel (sized for 720p video) would cover this 320×180 frame.
      OverlayOptions overlay_options;
      overlay_options.ui_scale = 0.4f;
      overlay_->BeginFrame(kWidth, kHeight, 1.0 / 30.0);
      overlay_->Draw(*panel, overlay_options, nullptr);
      overlay_->EndFrame();
    }
    Frame frame;
    context_->ReadFrame(&frame);
    return frame;
  }

  Frame RenderView(ViewMode view) {
    return Render(scene_, ComputeCamera(view, targets_, OrbitState{}), options_);
  }

  // The DSRV with its rim `height` above the aft seat, 0.3 m to port and yawed 5 degrees, seen
  // in the side view with the skirt camera's inset and its marks (the overlay at UI scale 0.4).
  Frame RenderLanding(double height) {
    const Eigen::Isometry3d X_sub = targets_.X_W_submarine;
    const Eigen::Vector3d seat = AftSeatCentre(X_sub);
    Eigen::Isometry3d X_dsrv = Eigen::Isometry3d::Identity();
    X_dsrv.linear() = Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_dsrv.translation() = seat + Eigen::Vector3d(0, 0.3, height - kSkirtRimZ);
    PlaceDsrv(&scene_, ids_, X_dsrv);
    targets_.X_W_dsrv = X_dsrv;
    SkirtCameraMarks marks;
    marks.seat_W = seat;
    marks.seat_normal_W = X_sub.linear().col(2);
    marks.offset = 0.3;
    marks.tilt = 0.0;
    marks.rim_height = height;
    renderer_->Draw(scene_, ComputeCamera(ViewMode::kSide, targets_, OrbitState{}), options_,
                    kWidth, kHeight);
    InstrumentPanel panel;
    panel.skirt_camera = ComputeSkirtInset(targets_, marks, kWidth, kHeight);
    DrawSkirtCamera(renderer_, &scene_, ids_, targets_, options_, panel.skirt_camera, kHeight);
    OverlayOptions overlay_options;
    overlay_options.ui_scale = 0.4f;
    overlay_options.instruments = false;
    overlay_->BeginFrame(kWidth, kHeight, 1.0 / 30.0);
    overlay_->Draw(panel, overlay_options, nullptr);
    overlay_->EndFrame();
    Frame frame;
    context_->ReadFrame(&frame);
    return frame;
  }

  static double MeanLuma(const Frame& f, int x0, int y0, int x1, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::uint8_t* p = f.Pixel(x, y);
        sum += 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      }
    }
    return sum / double((x1 - x0) * (y1 - y0));
  }

  void ExpectMatchesGolden(const std::string& name, const Frame& frame) {
    const std::string path = GoldenPath(name);
    const char* update = std::getenv("AVALON_UPDATE_GOLDEN");
    if (update != nullptr && std::string(update) == "1") {
      WritePng(path, frame);
      GTEST_SKIP() << "wrote " << path;
    }
    const Frame golden = ReadPng(path);
    ASSERT_EQ(golden.width, frame.width);
    ASSERT_EQ(golden.height, frame.height);
    const testing::ImageDifference d = testing::Compare(frame, golden, kFactor);
    if (Differs(d)) {
      WritePng(::testing::TempDir() + "/" + name + "_actual.png", frame);
    }
    EXPECT_LE(d.mean, kMaxMean) << name << ": " << d.Describe();
    EXPECT_LE(d.p99, kMaxP99) << name << ": " << d.Describe();
    EXPECT_LE(d.max, kMaxMax) << name << ": " << d.Describe();
    EXPECT_GE(d.ssim, kMinSsim) << name << ": " << d.Describe();
  }

  static OffscreenContext* context_;
  static Renderer* renderer_;
  static Overlay* overlay_;
  RenderScene scene_;
  DockingSceneIds ids_;
  ViewTargets targets_;
  DrawOptions options_;
};

OffscreenContext* RenderTest::context_ = nullptr;
Renderer* RenderTest::renderer_ = nullptr;
Overlay* RenderTest::overlay_ = nullptr;

using RenderGolden = RenderTest;
using RenderInvariant = RenderTest;

TEST_F(RenderGolden, TopViewMatchesGolden) {
  ExpectMatchesGolden("top", RenderView(ViewMode::kTop));
}
TEST_F(RenderGolden, SideViewMatchesGolden) {
  ExpectMatchesGolden("side", RenderView(ViewMode::kSide));
}
TEST_F(RenderGolden, DsrvViewMatchesGolden) {
  ExpectMatchesGolden("dsrv", RenderView(ViewMode::kDsrv));
}
TEST_F(RenderGolden, ChaseViewMatchesGolden) {
  ExpectMatchesGolden("chase", RenderView(ViewMode::kChase));
}
TEST_F(RenderGolden, OrbitViewMatchesGolden) {
  ExpectMatchesGolden("orbit", RenderView(ViewMode::kOrbit));
}

TEST_F(RenderGolden, GridAndInstrumentsMatchGolden) {
  options_.show_grid = true;
  options_.grid_centre_W = targets_.X_W_dsrv.translation();
  InstrumentPanel panel;
  panel.depth = 22.5;
  panel.ballast_pump_running = true;
  panel.mating_state = "approach";
  for (int i = 0; i < 100; ++i) panel.depth_history.Push(float(i) * 0.1f);
  ExpectMatchesGolden(
      "chase_grid_instruments",
      Render(scene_, ComputeCamera(ViewMode::kChase, targets_, OrbitState{}), options_, &panel));
}

// The DSRV 3 m above the aft seat, 0.3 m to port and yawed 5 degrees, in the landing: the side
// view with the skirt camera's inset and its marks.
TEST_F(RenderGolden, SkirtCameraInsetMatchesGolden) {
  ExpectMatchesGolden("side_skirt_camera", RenderLanding(3.0));
}

TEST_F(RenderGolden, MetricNoticesAMissingDsrv) {
  const Frame golden = ReadPng(GoldenPath("side"));
  scene_.SetVisible(ids_.dsrv, false);
  scene_.SetVisible(ids_.lamps, false);
  const testing::ImageDifference d = testing::Compare(RenderView(ViewMode::kSide), golden, kFactor);
  EXPECT_TRUE(Differs(d)) << d.Describe();
}

TEST_F(RenderGolden, MetricNoticesAMissingSubmarine) {
  const Frame golden = ReadPng(GoldenPath("top"));
  scene_.SetVisible(ids_.submarine, false);
  scene_.SetVisible(ids_.seat_ring, false);
  const testing::ImageDifference d = testing::Compare(RenderView(ViewMode::kTop), golden, kFactor);
  EXPECT_TRUE(Differs(d)) << d.Describe();
}

TEST_F(RenderGolden, MetricNoticesABlackFrame) {
  for (const char* name : {"top", "side", "dsrv", "chase", "orbit", "side_skirt_camera"}) {
    const Frame golden = ReadPng(GoldenPath(name));
    Frame black = golden;
    for (std::size_t i = 0; i < black.rgba.size(); i += 4) {
      black.rgba[i] = black.rgba[i + 1] = black.rgba[i + 2] = 0;
    }
    const testing::ImageDifference d = testing::Compare(black, golden, kFactor);
    EXPECT_TRUE(Differs(d)) << name << ": " << d.Describe();
  }
}

TEST_F(RenderGolden, MetricNoticesTheSkirtCameraLookingAtNothing) {
  // The inset with the seat and the hull gone (as if the skirt camera looked the wrong way).
  const Frame golden = ReadPng(GoldenPath("side_skirt_camera"));
  scene_.SetVisible(ids_.seat_ring, false);
  scene_.SetVisible(ids_.submarine, false);
  scene_.SetVisible(ids_.seabed, false);
  const Frame broken = RenderLanding(3.0);
  const testing::ImageDifference d = testing::Compare(broken, golden, kFactor);
  EXPECT_TRUE(Differs(d)) << d.Describe();
}

TEST_F(RenderGolden, MetricTellsViewsApart) {
  // The tolerance is loose enough for rasteriser noise but not for a different picture.
  const testing::ImageDifference d =
      testing::Compare(RenderView(ViewMode::kChase), RenderView(ViewMode::kOrbit), kFactor);
  EXPECT_TRUE(Differs(d)) << d.Describe();
}

TEST_F(RenderGolden, MetricNoticesTheDsrvMoved) {
  const CameraPose camera = ComputeCamera(ViewMode::kSide, targets_, OrbitState{});
  const Frame before = Render(scene_, camera, options_);
  Eigen::Isometry3d moved = targets_.X_W_dsrv;
  moved.translation() += Eigen::Vector3d(3.0, 0, -2.0);
  PlaceDsrv(&scene_, ids_, moved);
  const testing::ImageDifference d =
      testing::Compare(before, Render(scene_, camera, options_), kFactor);
  EXPECT_TRUE(Differs(d)) << d.Describe();
}

TEST_F(RenderInvariant, RenderingIsDeterministic) {
  const Frame a = RenderView(ViewMode::kSide);
  const Frame b = RenderView(ViewMode::kSide);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST_F(RenderInvariant, DistantWaterTakesTheWaterColourAndIsBlueGreen) {
  // Looking level into empty water: the background is the water colour (blue-green: G, B > R).
  CameraPose camera;
  camera.eye_W = Eigen::Vector3d(0, 0, 400);  // far above the scene, looking level
  camera.target_W = Eigen::Vector3d(100, 0, 400);
  const Frame f = Render(scene_, camera, options_);
  const std::uint8_t* p = f.Pixel(kWidth / 2, kHeight / 2);
  EXPECT_GT(p[1], p[0] + 10);
  EXPECT_GT(p[2], p[0] + 10);
}

TEST_F(RenderInvariant, FogFadesAnObjectIntoTheWaterWithDistance) {
  // Beer-Lambert: the contrast of a lit white box against the water falls as exp(-c d); at 5 m
  // it stands out, at 120 m (several extinction lengths) it is gone.
  RenderScene scene;
  Material white;
  white.albedo = {1, 1, 1};
  white.emissive = 1.0f;
  const MeshId box = scene.AddMesh(MakeBox({1, 1, 1}));
  const ObjectId id = scene.AddObject(box, white);
  CameraPose camera;
  camera.target_W = Eigen::Vector3d::Zero();
  auto contrast_at = [&](double distance) {
    camera.eye_W = Eigen::Vector3d(-distance, 0, 0);
    camera.fov_y = 2.0 * std::atan(2.0 / distance);  // the box fills the same screen fraction
    scene.SetVisible(id, true);
    const double with = MeanLuma(Render(scene, camera, options_), 150, 80, 170, 100);
    scene.SetVisible(id, false);
    const double without = MeanLuma(Render(scene, camera, options_), 150, 80, 170, 100);
    return with - without;
  };
  const double near = contrast_at(5.0);
  const double mid = contrast_at(20.0);
  const double far = contrast_at(120.0);
  EXPECT_GT(near, 60.0);
  EXPECT_GT(near, mid);
  EXPECT_GT(mid, far);
  // Under 1 % transmittance left at 120 m; the exposure and the display gamma, steep near black,
  // still show that as a few levels of 255, invisible beside the 60+ at 5 m.
  EXPECT_LT(std::abs(far), 5.0);
}

TEST_F(RenderInvariant, FloodlightsLightTheSeabedUnderTheDsrv) {
  // The same DSRV camera picture with the floodlights switched off is darker where they aim.
  const CameraPose camera = ComputeCamera(ViewMode::kDsrv, targets_, OrbitState{});
  const Frame lit = Render(scene_, camera, options_);
  RenderScene dark_scene;
  DockingSceneSettings no_lights;
  no_lights.floodlights = false;
  BuildDockingScene(&dark_scene, no_lights);
  const Frame dark = Render(dark_scene, camera, options_);
  EXPECT_GT(MeanLuma(lit, 100, 90, 220, 180), MeanLuma(dark, 100, 90, 220, 180) + 15.0);
}

TEST_F(RenderInvariant, ReferenceGridIsRedAndToggles) {
  const CameraPose camera = ComputeCamera(ViewMode::kChase, targets_, OrbitState{});
  const Frame off = Render(scene_, camera, options_);
  options_.show_grid = true;
  options_.grid_centre_W = targets_.X_W_dsrv.translation();
  const Frame on = Render(scene_, camera, options_);
  long red_gain = 0;
  long green_gain = 0;
  for (std::size_t i = 0; i < on.rgba.size(); i += 4) {
    red_gain += long(on.rgba[i]) - long(off.rgba[i]);
    green_gain += long(on.rgba[i + 1]) - long(off.rgba[i + 1]);
  }
  EXPECT_GT(red_gain, 2000);
  EXPECT_GT(red_gain, 2 * green_gain);
}

TEST_F(RenderInvariant, YUpWorldLooksLikeTheZUpWorld) {
  // Drake-style check: rotate the whole world (scene, lights, cameras and declared up) so that
  // y is up; every view must show the same picture.
  const Eigen::Matrix3d R_yup_zup =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  RenderScene rotated(R_yup_zup * Eigen::Vector3d::UnitZ());
  ASSERT_NEAR(rotated.up_W().y(), 1.0, 1e-12);
  DockingSceneSettings settings;
  settings.R_W_mesh = R_yup_zup;
  const DockingSceneIds ids = BuildDockingScene(&rotated, settings);
  ViewTargets targets;
  targets.X_W_dsrv = rotated.object(ids.dsrv).X_WO;
  targets.X_W_submarine = rotated.object(ids.submarine).X_WO;
  targets.up_W = rotated.up_W();
  for (int v = 0; v < kViewModeCount; ++v) {
    const auto view = static_cast<ViewMode>(v);
    OrbitState orbit;
    const Frame a = Render(scene_, ComputeCamera(view, targets_, orbit), options_);
    const Frame b = Render(rotated, ComputeCamera(view, targets, orbit), options_);
    const testing::ImageDifference d = testing::Compare(a, b, kFactor);
    EXPECT_LE(d.mean, kMaxMean) << ViewModeName(view) << ": " << d.Describe();
    EXPECT_GE(d.ssim, kMinSsim) << ViewModeName(view) << ": " << d.Describe();
  }
}

TEST_F(RenderInvariant, InstrumentOverlayDrawsInTheTopLeftCorner) {
  const CameraPose camera = ComputeCamera(ViewMode::kSide, targets_, OrbitState{});
  const Frame bare = Render(scene_, camera, options_);
  InstrumentPanel panel;
  const Frame with_panel = Render(scene_, camera, options_, &panel);
  const Frame a = testing::Downsample(bare, 10);
  const Frame b = testing::Downsample(with_panel, 10);
  // The panel hangs from the top-left corner; the right third of the picture stays the scene.
  int changed_top_left = 0;
  int changed_right = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const bool changed = std::abs(int(a.Pixel(x, y)[1]) - int(b.Pixel(x, y)[1])) > 4;
      if (x < a.width / 3 && y < a.height / 2) changed_top_left += changed ? 1 : 0;
      if (x >= 2 * a.width / 3) changed_right += changed ? 1 : 0;
    }
  }
  EXPECT_GT(changed_top_left, 20);
  EXPECT_EQ(changed_right, 0);
}

// Readability at the moment of contact, in the side view at 960x540 (the demo's default size):
// the DSRV's pixels (where the picture changes when the DSRV's hull is hidden, its lights left
// on) against the background around them. Michelson contrast of the mean luma (Y' = 0.299 R +
// 0.587 G + 0.114 B of the displayed values) of the DSRV and of a band around its bounding box,
// and the fraction of the frame it covers.
//   Thresholds: contrast >= 0.18 (a shape clearly set off, not a dim silhouette; measured 0.21
//   with this look); coverage >= 4 % of the frame (the wide view no longer shows a 110 m hull
//   at a tiny scale; measured 5.6 %).
TEST(RenderReadability, DsrvStandsOutAndFillsThePictureAtContact) {
  constexpr int kW = 960;
  constexpr int kH = 540;
  OffscreenContext context(kW, kH);
  Renderer renderer(OffscreenContext::Loader());
  RenderScene scene;
  DockingSceneSettings settings;
  settings.mesh_dir = std::string(AVALON_SOURCE_DIR) + "/assets/meshes";  // the demo's meshes
  const DockingSceneIds ids = BuildDockingScene(&scene, settings);
  ViewTargets targets;
  targets.X_W_submarine = scene.object(ids.submarine).X_WO;
  targets.up_W = scene.up_W();
  Eigen::Isometry3d X_dsrv = Eigen::Isometry3d::Identity();
  X_dsrv.translation() = AftSeatCentre(targets.X_W_submarine) - Eigen::Vector3d(0, 0, kSkirtRimZ);
  PlaceDsrv(&scene, ids, X_dsrv);
  targets.X_W_dsrv = X_dsrv;
  DrawOptions options;
  options.look.marine_snow = 0;  // particles in front of the hull are not the hull
  const CameraPose camera = ComputeCamera(ViewMode::kSide, targets, OrbitState{});
  auto render = [&] {
    renderer.Draw(scene, camera, options, kW, kH);
    Frame f;
    context.ReadFrame(&f);
    return f;
  };
  const Frame with = render();
  scene.SetVisible(ids.dsrv, false);
  scene.SetVisible(ids.lamps, false);
  const Frame without = render();
  auto luma = [](const std::uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; };
  std::vector<char> mask(std::size_t(kW * kH), 0);
  int x0 = kW, y0 = kH, x1 = -1, y1 = -1;
  double dsrv_sum = 0;
  long dsrv_count = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* a = with.Pixel(x, y);
      const std::uint8_t* b = without.Pixel(x, y);
      const int diff =
          std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
      if (diff <= 3) continue;
      mask[std::size_t(y * kW + x)] = 1;
      dsrv_sum += luma(a);
      ++dsrv_count;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  ASSERT_GT(dsrv_count, 0) << "the DSRV is not in the picture";
  // The background: a band a quarter of the box's height wide around the box, minus the DSRV.
  const int band = std::max(4, (y1 - y0) / 4);
  double bg_sum = 0;
  long bg_count = 0;
  for (int y = std::max(0, y0 - band); y <= std::min(kH - 1, y1 + band); ++y) {
    for (int x = std::max(0, x0 - band); x <= std::min(kW - 1, x1 + band); ++x) {
      const bool inside = x >= x0 && x <= x1 && y >= y0 && y <= y1;
      if (inside || mask[std::size_t(y * kW + x)]) continue;
      bg_sum += luma(with.Pixel(x, y));
      ++bg_count;
    }
  }
  ASSERT_GT(bg_count, 0);
  const double l_dsrv = dsrv_sum / double(dsrv_count);
  const double l_bg = bg_sum / double(bg_count);
  const double contrast = std::abs(l_dsrv - l_bg) / (l_dsrv + l_bg);
  const double coverage = double(dsrv_count) / double(kW * kH);
  std::printf("DSRV at contact: mean luma %.1f against %.1f: contrast %.3f; covers %.1f %%\n",
              l_dsrv, l_bg, contrast, 100.0 * coverage);
  EXPECT_GE(contrast, 0.18);
  EXPECT_GE(coverage, 0.04);
}

}  // namespace
}  // namespace avalon
