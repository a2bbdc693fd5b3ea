// The instructor station (--dis-view) at 1280×720 under OSMesa (llvmpipe), hearing a fleet of
// Ghosts: each frame places them (moving), fills the instructor table and draws scene and
// overlay, as the window does. Target: a 30 fps frame (≤ 33 ms) at 1,000 entities.
// Run from a Release build: ./instructor_benchmark
#include <benchmark/benchmark.h>
#include <time.h>

#include <string>

#include "demo_scene.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "support/ghost_fleet.h"

namespace avalon {
namespace {

// NED axes in the demo's world (x east, y north, z up), as the demo maps them.
const Eigen::Matrix3d kR_WN = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Arg: entities heard. All of them in view, seen from above (the worst case for drawing).
void BM_InstructorStationFrame1280x720(benchmark::State& state) {
  constexpr int kWidth = 1280, kHeight = 720;
  const int count = int(state.range(0));
  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader());
  Overlay overlay(OffscreenContext::Loader());
  const Eigen::Isometry3d X_W_submarine = DefaultSubmarinePose();
  DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes",
                  -X_W_submarine.translation().z() + 6.0, X_W_submarine);
  const Eigen::Vector3d centre_W = X_W_submarine.translation() + Eigen::Vector3d(0, 0, 20);
  std::vector<RemoteEntity> fleet =
      testing::GhostFleet(count, 40, 6.0, kR_WN.transpose() * centre_W);
  CameraPose camera;
  camera.target_W = centre_W;
  camera.eye_W = centre_W + Eigen::Vector3d(0, 0, 170);
  camera.up_W = Eigen::Vector3d::UnitY();
  InstrumentPanel panel;
  panel.instructor_station = true;
  OverlayOptions overlay_options;
  Frame frame;
  double now = 0;
  auto draw_frame = [&] {
    now += 1.0 / 30.0;
    for (RemoteEntity& e : fleet) e.position_ned.x() += 0.01;  // the fleet moves north
    scene.PlaceRemote(fleet, kR_WN);
    panel.remote_entities.clear();
    for (const RemoteEntity& e : fleet) {
      panel.remote_entities.push_back(MakeRemoteEntityRow(e, nullptr, now));
    }
    renderer.Draw(scene.scene(), camera, DrawOptions{}, kWidth, kHeight);
    overlay.BeginFrame(kWidth, kHeight, 1.0 / 30.0);
    overlay.Draw(panel, overlay_options, nullptr);
    overlay.EndFrame();
    context.ReadFrame(&frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  };
  draw_frame();  // llvmpipe compiles the shader variants on first use
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) draw_frame();
  state.counters["process_cpu_ms"] =
      1e3 * (ProcessCpuSeconds() - cpu_start) / double(state.iterations());
  state.counters["instances_drawn"] = renderer.last_draw().instances;
}
BENCHMARK(BM_InstructorStationFrame1280x720)
    ->Arg(2)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
