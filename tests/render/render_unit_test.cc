// Renderer pieces that need no OpenGL: cameras, scene, meshes, strip charts, progress bar, PNG and
// video output.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "avalon/error.h"
#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/image_io.h"
#include "render/instruments.h"
#include "render/mesh.h"
#include "render/progress_bar.h"
#include "render/scene.h"
#include "render/video_writer.h"

namespace avalon {
namespace {

ViewTargets LevelTargets() {
  ViewTargets t;
  t.X_W_dsrv.translation() = Eigen::Vector3d(-40, 0, -20);
  t.X_W_submarine.translation() = Eigen::Vector3d(0, 0, -35);
  return t;
}

TEST(Camera, TopViewLooksStraightDownOnTheDsrvAndItsSeat) {
  ViewTargets t = LevelTargets();
  t.seat_W = Eigen::Vector3d(-10, 0, -30);
  const CameraPose c = ComputeCamera(ViewMode::kTop, t, OrbitState{});
  const Eigen::Vector3d look = (c.target_W - c.eye_W).normalized();
  EXPECT_NEAR(look.dot(-t.up_W), 1.0, 1e-12);
  // Aimed between the two, on the line joining them.
  const Eigen::Vector3d dsrv = t.X_W_dsrv.translation();
  const Eigen::Vector3d along = (t.seat_W - dsrv).normalized();
  const double s = (c.target_W - dsrv).dot(along);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, (t.seat_W - dsrv).norm());
  EXPECT_LT((c.target_W - dsrv - s * along).norm(), 1e-9);
}

TEST(Camera, SideViewIsAbeamOfTheSubmarineLookingSlightlyDown) {
  const ViewTargets t = LevelTargets();
  const CameraPose c = ComputeCamera(ViewMode::kSide, t, OrbitState{});
  const Eigen::Vector3d look = (c.target_W - c.eye_W).normalized();
  EXPECT_NEAR(look.dot(Eigen::Vector3d::UnitX()), 0.0, 1e-9);  // perpendicular to the hull axis
  EXPECT_LT(look.dot(t.up_W), -0.05);                          // a little down, onto the deck
  EXPECT_GT(look.dot(t.up_W), -0.25);                          // but still a side view
}

TEST(Camera, TopAndSideViewsKeepTheDsrvAndSeatInFrameAndTheDsrvLarge) {
  // Along an approach from 40 m astern and 20 m above the seat down onto it, both ends of the
  // DSRV and the seat stay in the 16:9 picture; on the seat the DSRV spans over a third of it.
  ViewTargets t;
  t.X_W_submarine.translation() = Eigen::Vector3d(0, 0, -35);
  t.seat_W = Eigen::Vector3d(-10, 0, -29.82);
  constexpr double kAspect = 16.0 / 9.0;
  for (const ViewMode view : {ViewMode::kTop, ViewMode::kSide}) {
    double last_span = 0;
    for (double f = 1.0; f >= -1e-9; f -= 0.1) {
      t.X_W_dsrv.translation() = t.seat_W + Eigen::Vector3d(-40 * f, 0, 1.8 + 20 * f);
      const CameraPose c = ComputeCamera(view, t, OrbitState{});
      Eigen::Vector2d bow, stern, seat;
      ASSERT_TRUE(ProjectToNdc(c, kAspect, t.X_W_dsrv * Eigen::Vector3d(7.5, 0, 0), &bow));
      ASSERT_TRUE(ProjectToNdc(c, kAspect, t.X_W_dsrv * Eigen::Vector3d(-7.5, 0, 0), &stern));
      ASSERT_TRUE(ProjectToNdc(c, kAspect, t.seat_W, &seat));
      for (const Eigen::Vector2d& p : {bow, stern, seat}) {
        EXPECT_LT(p.cwiseAbs().maxCoeff(), 0.98) << ViewModeName(view) << " at f = " << f;
      }
      last_span = 0.5 * (bow - stern).norm();  // fraction of the frame's width (NDC spans 2)
    }
    EXPECT_GT(last_span, 0.35) << ViewModeName(view);
  }
}

TEST(Camera, SkirtCameraLooksDownTheSkirtWithTheBowUp) {
  ViewTargets t = LevelTargets();
  t.X_W_dsrv.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const CameraPose c = SkirtCamera(t);
  const Eigen::Vector3d look = (c.target_W - c.eye_W).normalized();
  EXPECT_NEAR(look.dot(-t.up_W), 1.0, 1e-12);  // level DSRV: straight down
  EXPECT_TRUE(c.eye_W.isApprox(t.X_W_dsrv * t.p_skirt_camera_dsrv));
  // A point ahead of the DSRV (below it) is in the upper half of the picture.
  Eigen::Vector2d ndc;
  ASSERT_TRUE(ProjectToNdc(c, 4.0 / 3.0, t.X_W_dsrv * Eigen::Vector3d(1.0, 0, -3.0), &ndc));
  EXPECT_GT(ndc.y(), 0.1);
  EXPECT_NEAR(ndc.x(), 0.0, 1e-5);
}

TEST(Camera, DsrvCameraTurnsWithTheDsrv) {
  // Drake-style: rotate the DSRV 90° in yaw and the camera's offset and view turn with it.
  ViewTargets t = LevelTargets();
  const CameraPose a = ComputeCamera(ViewMode::kDsrv, t, OrbitState{});
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.X_W_dsrv.linear() = R;
  const CameraPose b = ComputeCamera(ViewMode::kDsrv, t, OrbitState{});
  const Eigen::Vector3d p = t.X_W_dsrv.translation();
  EXPECT_TRUE((b.eye_W - p).isApprox(R * (a.eye_W - p), 1e-12));
  EXPECT_TRUE((b.target_W - p).isApprox(R * (a.target_W - p), 1e-12));
  const Eigen::Vector3d look = (a.target_W - a.eye_W).normalized();
  EXPECT_NEAR(std::asin(-look.z()), t.dsrv_camera_tilt, 1e-12);  // forward and down
}

TEST(Camera, OrbitKeepsItsDistanceAndClampsIt) {
  const ViewTargets t = LevelTargets();
  OrbitState orbit;
  orbit.distance = 25;
  EXPECT_NEAR((ComputeCamera(ViewMode::kOrbit, t, orbit).eye_W - t.X_W_dsrv.translation()).norm(),
              25.0, 1e-9);
  orbit.distance = 1e9;
  EXPECT_NEAR((ComputeCamera(ViewMode::kOrbit, t, orbit).eye_W - t.X_W_dsrv.translation()).norm(),
              500.0, 1e-9);
}

TEST(Camera, ViewMatrixMapsTheTargetOntoTheNegativeZAxis) {
  CameraPose c;
  c.eye_W = Eigen::Vector3d(3, -4, 7);
  c.target_W = Eigen::Vector3d(-2, 5, 1);
  const Eigen::Vector4f p = ViewMatrix(c) * Eigen::Vector4f(-2, 5, 1, 1);
  const float d = float((c.target_W - c.eye_W).norm());
  EXPECT_NEAR(p.x(), 0, 1e-4);
  EXPECT_NEAR(p.y(), 0, 1e-4);
  EXPECT_NEAR(p.z(), -d, 1e-4);
}

TEST(Camera, ViewNamesRoundTripAndCycle) {
  ViewMode v = ViewMode::kTop;
  for (int i = 0; i < kViewModeCount; ++i) {
    ViewMode parsed = ViewMode::kOrbit;
    ASSERT_TRUE(ParseViewMode(ViewModeName(v), &parsed));
    EXPECT_EQ(parsed, v);
    v = NextView(v);
  }
  EXPECT_EQ(v, ViewMode::kTop);
  ViewMode unchanged = ViewMode::kSide;
  EXPECT_FALSE(ParseViewMode("periscope", &unchanged));
  EXPECT_EQ(unchanged, ViewMode::kSide);
}

TEST(Scene, LightsFollowTheirParentObject) {
  RenderScene scene;
  const ObjectId body = scene.AddObject(scene.AddMesh(MakeBox({1, 1, 1})), Material{});
  SpotLight light;
  light.parent = body;
  light.p_OoL_O = Eigen::Vector3d(2, 0, 0);
  light.direction_O = Eigen::Vector3d(1, 0, -1);
  scene.AddSpotLight(light);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(10, 0, 0);
  scene.SetPose(body, X);
  EXPECT_TRUE(scene.LightPosition_W(0).isApprox(Eigen::Vector3d(10, 2, 0)));
  EXPECT_TRUE(scene.LightDirection_W(0).isApprox(Eigen::Vector3d(0, 1, -1).normalized()));
}

TEST(Scene, NonFinitePosesAreIgnoredAndBadLightsRejected) {
  RenderScene scene;
  const ObjectId body = scene.AddObject(scene.AddMesh(MakeBox({1, 1, 1})), Material{});
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  scene.SetPose(body, bad);
  EXPECT_TRUE(scene.object(body).X_WO.matrix().allFinite());
  scene.SetPose(99, Eigen::Isometry3d::Identity());  // unknown id: ignored
  SpotLight light;
  light.parent = 42;
  EXPECT_THROW(scene.AddSpotLight(light), std::out_of_range);
  light.parent = body;
  light.outer_angle = light.inner_angle;
  EXPECT_THROW(scene.AddSpotLight(light), std::invalid_argument);
  EXPECT_THROW(RenderScene(Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(Mesh, BoxHasTwelveOutwardTriangles) {
  const MeshData box = MakeBox({1, 2, 3});
  ASSERT_EQ(box.TriangleCount(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    const Eigen::Vector3f& a = box.positions[box.indices[3 * t]];
    const Eigen::Vector3f& b = box.positions[box.indices[3 * t + 1]];
    const Eigen::Vector3f& c = box.positions[box.indices[3 * t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    EXPECT_GT(n.dot((a + b + c) / 3), 0) << "triangle " << t << " faces inward";
  }
  EXPECT_TRUE(box.BoundsMax().isApprox(Eigen::Vector3f(1, 2, 3)));
}

TEST(Mesh, ClosedSurfacesAreToldFromOpenOnesWithTheirOutwardWinding) {
  // Closed, counter-clockwise out, although the box's faces have vertices of their own.
  EXPECT_EQ(ClosedSurfaceSides(MakeBox({1, 2, 3})), SurfaceSides::kCounterClockwiseOut);
  EXPECT_EQ(ClosedSurfaceSides(MakeEllipsoid({7.5f, 1.2f, 1.2f}, 40, 16)),
            SurfaceSides::kCounterClockwiseOut);
  // Two closed parts that overlap are still closed part by part.
  MeshData two = MakeBox({1, 1, 1});
  AppendMesh(&two, MakeEllipsoid({1, 1, 1}), Eigen::Affine3f(Eigen::Translation3f(0.5f, 0, 0)));
  EXPECT_EQ(ClosedSurfaceSides(two), SurfaceSides::kCounterClockwiseOut);
  // Turned inside out: clockwise out.
  MeshData inside_out = MakeBox({1, 2, 3});
  for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) {
    std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
  }
  EXPECT_EQ(ClosedSurfaceSides(inside_out), SurfaceSides::kClockwiseOut);
  // One part each way round: neither side may be culled.
  MeshData mixed = MakeBox({1, 1, 1});
  AppendMesh(&mixed, inside_out, Eigen::Affine3f(Eigen::Translation3f(5, 0, 0)));
  EXPECT_EQ(ClosedSurfaceSides(mixed), SurfaceSides::kBoth);
  // Open: a terrain sheet, and a box with a face missing.
  EXPECT_EQ(ClosedSurfaceSides(MakeTerrain(10, 4, 0.5f)), SurfaceSides::kBoth);
  MeshData open_box = MakeBox({1, 1, 1});
  open_box.indices.resize(open_box.indices.size() - 6);
  EXPECT_EQ(ClosedSurfaceSides(open_box), SurfaceSides::kBoth);
  // One triangle flipped: the winding is inconsistent.
  MeshData flipped = MakeBox({1, 1, 1});
  std::swap(flipped.indices[1], flipped.indices[2]);
  EXPECT_EQ(ClosedSurfaceSides(flipped), SurfaceSides::kBoth);
  EXPECT_EQ(ClosedSurfaceSides(MeshData{}), SurfaceSides::kBoth);
}

TEST(Mesh, LoadsAnOffFileAndTriangulatesItsQuads) {
  const std::string path = ::testing::TempDir() + "/render_quad.off";
  std::ofstream(path) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  const MeshData mesh = LoadMesh(path);
  EXPECT_EQ(mesh.TriangleCount(), 2u);
  for (const Eigen::Vector3f& n : mesh.normals) EXPECT_NEAR(std::abs(n.z()), 1.0f, 1e-5f);
}

TEST(Mesh, MissingOrMalformedFilesRaiseConfigErrorNamingTheFile) {
  const std::string missing = ::testing::TempDir() + "/no_such_mesh.off";
  try {
    LoadMesh(missing);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), missing);
  }
  const std::string garbage = ::testing::TempDir() + "/garbage_mesh.off";
  std::ofstream(garbage) << "OFF\n3 1 0\n0 0 0\n1 zero 0\n";
  EXPECT_THROW(LoadMesh(garbage), ConfigError);
}

TEST(Mesh, DockingSceneFallsBackToPrimitivesWithoutAssets) {
  RenderScene scene;
  bool primitives = false;
  DockingSceneSettings settings;
  settings.mesh_dir = ::testing::TempDir() + "/no_meshes_here";
  const DockingSceneIds ids = BuildDockingScene(&scene, settings, &primitives);
  EXPECT_TRUE(primitives);
  EXPECT_EQ(scene.lights().size(), 4u);  // three on the DSRV, one on the seabed light
  // The DSRV primitive has the real DSRV's 15 m length (docs/references.md).
  const MeshData& dsrv = scene.meshes()[scene.object(ids.dsrv).mesh];
  EXPECT_NEAR(dsrv.BoundsMax().x() - dsrv.BoundsMin().x(), 15.0f, 0.01f);
}

TEST(StripChart, KeepsTheNewestSamplesInOrder) {
  StripChart chart;
  for (int i = 0; i < int(StripChart::kCapacity) + 10; ++i) chart.Push(float(i));
  ASSERT_EQ(chart.size(), StripChart::kCapacity);
  EXPECT_EQ(chart[0], 10.0f);
  EXPECT_EQ(chart[chart.size() - 1], float(StripChart::kCapacity + 9));
  EXPECT_EQ(chart.data()[chart.offset()], 10.0f);  // what ImGui::PlotLines starts from
  EXPECT_EQ(chart.Min(), 10.0f);
  chart.Clear();
  EXPECT_EQ(chart.size(), 0u);
}

TEST(InstructorStation, ListsOnlyWhatAnEntityStatePduCarries) {
  // IEEE 1278.1 Entity State: marking, entity type, location, orientation, linear velocity and
  // the dead-reckoning algorithm; plus the station's own Ghost error and time since last heard.
  RemoteEntityRow row;
  row.marking = "DSRV-1";
  row.entity_type = "1:4:225:6:1:0:0";
  row.depth = 137.9;
  row.heading_deg = 90.0;
  row.speed = 0.42;
  row.dead_reckoning = "DRM_RVW";
  row.since_heard = 0.7;
  row.ghost_error = 0.05;
  std::vector<std::string> labels;
  std::string values;
  for (const auto& [label, value] : RemoteEntityFields(row)) {
    labels.push_back(label);
    values += value + "|";
  }
  EXPECT_EQ(labels,
            (std::vector<std::string>{"Marking", "Entity type", "Position", "Attitude", "Speed",
                                      "Dead reckoning", "Last heard", "Ghost error"}));
  for (const char* shown : {"DSRV-1", "1:4:225:6:1:0:0", "depth 137.9 m", "heading 90.0 deg",
                            "0.42 m/s", "DRM_RVW", "0.7 s ago", "0.05 m"}) {
    EXPECT_NE(values.find(shown), std::string::npos) << shown << " in " << values;
  }
  // What a PDU does not carry is named as unknown, never shown as a value.
  for (const char* absent : {"Propulsor", "Thruster", "Ballast", "Skirt", "Mating", "rpm"}) {
    for (const std::string& label : labels) EXPECT_EQ(label.find(absent), std::string::npos);
  }
  const std::string unknown = kNotInEntityStatePdu;
  for (const char* named : {"propulsor", "thrusters", "ballast", "skirt pressure"}) {
    EXPECT_NE(unknown.find(named), std::string::npos) << named;
  }
}

TEST(ProgressBar, ShowsFractionAndEstimatesTimeLeft) {
  std::ostringstream out;
  ProgressBar bar(60.0, out, 10);
  const std::string line = bar.Update(15.0, 5.0);
  EXPECT_EQ(line.substr(0, 12), "[##        ]");
  EXPECT_NE(line.find(" 25%"), std::string::npos);
  EXPECT_NE(line.find("ETA 15 s"), std::string::npos);  // 5 s for a quarter: 15 s to go
  bar.Update(15.1, 5.1);                                // same percentage: not redrawn
  bar.Finish(20.0);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 2);
  EXPECT_NE(text.find("100%"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(bar.Line(std::nan(""), 1.0).substr(0, 12), "[          ]");
}

TEST(ProgressBar, WritesAPlainLineEveryTenPercentIntoALog) {
  std::ostringstream out;
  ProgressBar bar(60.0, out, 10, ProgressStyle::kPlainLines);
  for (int i = 0; i <= 6000; ++i) bar.Update(0.01 * i, 0.001 * i);  // each frame of a long run
  bar.Finish(7.0);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 0);
  // 0 %, 10 %, ..., 90 % from Update and 100 % from Finish.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);
  EXPECT_NE(text.find(" 50%"), std::string::npos);
  EXPECT_EQ(text.find(" 51%"), std::string::npos);
  EXPECT_LT(text.size(), 11u * 60u);
  EXPECT_EQ(ProgressStyleFor(nullptr), ProgressStyle::kPlainLines);
}

Frame Gradient(int width, int height, int phase) {
  Frame f;
  f.width = width;
  f.height = height;
  f.rgba.resize(std::size_t(width * height * 4));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &f.rgba[std::size_t(4 * (y * width + x))];
      p[0] = std::uint8_t((x + phase) * 4);
      p[1] = std::uint8_t(y * 4);
      p[2] = 128;
      p[3] = 255;
    }
  }
  return f;
}

TEST(ImageIo, PngRoundTripsExactly) {
  const Frame f = Gradient(33, 17, 0);
  const std::string path = ::testing::TempDir() + "/render_roundtrip.png";
  WritePng(path, f);
  const Frame g = ReadPng(path);
  EXPECT_EQ(g.width, 33);
  EXPECT_EQ(g.height, 17);
  EXPECT_EQ(g.rgba, f.rgba);
  EXPECT_THROW(ReadPng(::testing::TempDir() + "/missing.png"), ConfigError);
}

TEST(VideoWriter, WritesPngFramesWhenAsked) {
  const std::string dir = ::testing::TempDir() + "/render_frames";
  VideoWriter writer(dir + ".mp4", 16, 8, 30, /*force_png_frames=*/true);
  EXPECT_EQ(writer.format(), VideoFormat::kPngFrames);
  writer.Write(Gradient(16, 8, 0));
  writer.Write(Gradient(16, 8, 1));
  writer.Close();
  EXPECT_EQ(ReadPng(writer.output() + "/frame_00001.png").rgba, Gradient(16, 8, 1).rgba);
  EXPECT_THROW(writer.Write(Gradient(8, 8, 0)), std::runtime_error);
}

TEST(VideoWriter, EncodesAnMp4ThroughFfmpeg) {
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const std::string path = ::testing::TempDir() + "/render_video.mp4";
  std::remove(path.c_str());
  {
    VideoWriter writer(path, 65, 33, 10);  // odd size: padded to even for yuv420p
    ASSERT_EQ(writer.format(), VideoFormat::kMp4);
    for (int i = 0; i < 10; ++i) writer.Write(Gradient(65, 33, i));
    writer.Close();
    EXPECT_EQ(writer.frames_written(), 10);
  }
  std::ifstream file(path, std::ios::binary);
  std::string head(12, '\0');
  file.read(head.data(), 12);
  EXPECT_EQ(head.substr(4, 4), "ftyp");  // an ISO base media (MP4) file
}

TEST(VideoWriter, ReportsAnUnwritableOutput) {
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on PATH";
  // A folder that takes no file is found before ffmpeg starts, and named with the reason.
  try {
    VideoWriter writer("/nonexistent-dir/x/video.mp4", 16, 16, 10);
    for (int i = 0; i < 200; ++i) writer.Write(Gradient(16, 16, i));
    writer.Close();
    ADD_FAILURE() << "a video was written under /nonexistent-dir";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent-dir/x/video.mp4: cannot create the video (No such file or directory)");
  }
}

}  // namespace
}  // namespace avalon
