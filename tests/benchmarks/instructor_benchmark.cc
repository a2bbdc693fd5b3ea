// The instructor station (--dis-view) at 1280×720 under OSMesa (llvmpipe), hearing a fleet of
// Ghosts over DIS: each frame its listener takes the PDUs that arrived (heartbeats, spread over
// the frames) and dead-reckons every Ghost, the scene places them, the panel's rows are filled,
// and scene and overlay are drawn and read back, as the headless station does. Issue 17's check:
// a 30 fps frame (≤ 33.3 ms wall) at 1,000 entities, in the station's tactical view.
// Run from a Release build: ./instructor_benchmark
//
// Counters: frame_wall_ms (wall time per frame), process_cpu_ms (CPU time per frame of all the
// process's threads, llvmpipe's included: less sensitive than wall time to a loaded machine),
// ghosts_cpu_ms (the CPU of the per-Ghost work alone: listener, placing, rows), instances_drawn.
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

double Seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Arg: entities heard. All of them in view, seen from above (the worst case for drawing).
void BM_InstructorStationFrame1280x720(benchmark::State& state, ShadingStyle style) {
  constexpr int kWidth = 1280, kHeight = 720;
  constexpr double kFrame = 1.0 / 30.0;        // [s]
  constexpr double kHeartbeat = 5.0;           // [s], PlayerSettings' default
  const Eigen::Vector3d kVelocity(0.3, 0, 0);  // [m/s] NED: the fleet moves north
  const int count = int(state.range(0));
  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader());
  Overlay overlay(OffscreenContext::Loader());
  const Eigen::Isometry3d X_W_submarine = DefaultSubmarinePose();
  DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes",
                  -X_W_submarine.translation().z() + 6.0, X_W_submarine);
  const Eigen::Vector3d centre_W = X_W_submarine.translation() + Eigen::Vector3d(0, 0, 20);
  const std::vector<RemoteEntity> start =
      testing::GhostFleet(count, 40, 6.0, kR_WN.transpose() * centre_W);
  DisListener listener = DisListener::WithoutSocket(DisListenerSettings{});
  double now = 0;
  for (const RemoteEntity& e : start) testing::HearEntity(&listener, e, kVelocity, now);
  // Straight and level, so only the heartbeats are sent: count / (heartbeat × 30 fps) a frame.
  const double pdus_per_frame = double(count) * kFrame / kHeartbeat;
  double due = 0;
  std::size_t next = 0;
  CameraPose camera;
  camera.target_W = centre_W;
  camera.eye_W = centre_W + Eigen::Vector3d(0, 0, 170);
  camera.up_W = Eigen::Vector3d::UnitY();
  DrawOptions options;
  options.style = style;
  InstrumentPanel panel;
  OverlayOptions overlay_options;
  Frame frame;
  double ghosts_cpu = 0;
  auto draw_frame = [&] {
    now += kFrame;
    const double ghosts_start = Seconds(CLOCK_THREAD_CPUTIME_ID);
    for (due += pdus_per_frame; due >= 1; due -= 1) {
      RemoteEntity e = start[next];
      e.position_ned += kVelocity * now;
      testing::HearEntity(&listener, e, kVelocity, now);
      next = (next + 1) % start.size();
    }
    listener.Poll(now);
    scene.PlaceRemote(listener.entities(), kR_WN);
    FillInstructorPanel(listener, now, &panel);
    panel.sim_time = now;
    ghosts_cpu += Seconds(CLOCK_THREAD_CPUTIME_ID) - ghosts_start;
    renderer.Draw(scene.scene(), camera, options, kWidth, kHeight);
    overlay.BeginFrame(kWidth, kHeight, kFrame);
    overlay.Draw(panel, overlay_options, nullptr);
    overlay.EndFrame();
    context.ReadFrame(&frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  };
  draw_frame();  // llvmpipe compiles the shader variants on first use
  ghosts_cpu = 0;
  const double cpu_start = Seconds(CLOCK_PROCESS_CPUTIME_ID);
  const double wall_start = Seconds(CLOCK_MONOTONIC);
  for (auto _ : state) draw_frame();
  const double frames = double(state.iterations());
  state.counters["frame_wall_ms"] = 1e3 * (Seconds(CLOCK_MONOTONIC) - wall_start) / frames;
  state.counters["process_cpu_ms"] = 1e3 * (Seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_start) / frames;
  state.counters["ghosts_cpu_ms"] = 1e3 * ghosts_cpu / frames;
  state.counters["instances_drawn"] = renderer.last_draw().instances;
  state.counters["entities_heard"] = double(listener.entities().size());
}
// The station's view (--dis-view), then the docking demo's look (--dis-view --underwater-look).
BENCHMARK_CAPTURE(BM_InstructorStationFrame1280x720, tactical, ShadingStyle::kTactical)
    ->Arg(2)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_InstructorStationFrame1280x720, underwater, ShadingStyle::kUnderwater)
    ->Arg(2)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
