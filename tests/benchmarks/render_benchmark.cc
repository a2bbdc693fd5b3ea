// One 1280×720 frame of the docking scene under OSMesa (llvmpipe): target ≤ 40 ms.
// Run from a Release build: ./render_benchmark
//
// On a shared machine the wall time measures the other loads as much as the frame: the counter
// process_cpu_ms (the process's CPU time per frame, llvmpipe's rasteriser threads included) does
// not. LP_NUM_THREADS=0 rasterises in the calling thread, which removes the threads' hand-over.
#include <benchmark/benchmark.h>
#include <time.h>

#include <string>

#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/renderer.h"

namespace avalon {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// The docking scene from the asset meshes, the grid on, and an instrument panel with history.
struct FrameBench {
  FrameBench(int msaa, bool overlay_on, bool beams)
      : context(kWidth, kHeight),
        renderer(OffscreenContext::Loader(), msaa),
        overlay(OffscreenContext::Loader()),
        draw_overlay(overlay_on) {
    DockingSceneSettings settings;
    settings.mesh_dir = std::string(AVALON_ASSETS_DIR) + "/meshes";
    const DockingSceneIds ids = BuildDockingScene(&scene, settings);
    targets.X_W_dsrv = scene.object(ids.dsrv).X_WO;
    targets.X_W_submarine = scene.object(ids.submarine).X_WO;
    options.show_grid = true;
    options.look.beam_scatter = beams ? options.look.beam_scatter : 0.0f;
    options.grid_centre_W = targets.X_W_dsrv.translation();
    for (int i = 0; i < 200; ++i) panel.depth_history.Push(float(i));
    // Warm up outside the timing: llvmpipe compiles each shader variant on first use.
    for (int v = 0; v < kViewModeCount; ++v) DrawFrame(static_cast<ViewMode>(v));
  }

  // One whole frame: the scene, the overlay, and the pixels read back.
  [[gnu::noinline]] void DrawFrame(ViewMode mode) {
    renderer.Draw(scene, ComputeCamera(mode, targets, OrbitState{}), options, kWidth, kHeight);
    if (draw_overlay) {
      overlay.BeginFrame(kWidth, kHeight, 1.0 / 30.0);
      overlay.Draw(panel, OverlayOptions{}, nullptr);
      overlay.EndFrame();
    }
    context.ReadFrame(&frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }

  OffscreenContext context;
  Renderer renderer;
  Overlay overlay;
  bool draw_overlay;
  RenderScene scene;
  ViewTargets targets;
  DrawOptions options;
  InstrumentPanel panel;
  Frame frame;
};

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Args: MSAA samples, overlay on (1) or off (0), floodlight beams in the water on (1) or off (0).
void BM_OsmesaFrame1280x720(benchmark::State& state) {
  FrameBench bench(int(state.range(0)), state.range(1) != 0, state.range(2) != 0);
  int view = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    // Cycle the views so the figure is an average over them.
    bench.DrawFrame(static_cast<ViewMode>(view++ % kViewModeCount));
  }
  state.counters["process_cpu_ms"] =
      1e3 * (ProcessCpuSeconds() - cpu_start) / double(state.iterations());
}
BENCHMARK(BM_OsmesaFrame1280x720)
    ->Args({4, 1, 1})
    ->Args({1, 1, 1})
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
