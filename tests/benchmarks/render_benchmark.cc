// One 1280×720 frame of the docking scene under OSMesa (llvmpipe): target ≤ 40 ms.
// Run from a Release build: ./render_benchmark
#include <benchmark/benchmark.h>

#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/renderer.h"

namespace avalon {
namespace {

// Args: MSAA samples, overlay on (1) or off (0), floodlight beams in the water on (1) or off (0).
void BM_OsmesaFrame1280x720(benchmark::State& state) {
  constexpr int kWidth = 1280;
  constexpr int kHeight = 720;
  OffscreenContext context(kWidth, kHeight);
  Renderer renderer(OffscreenContext::Loader(), int(state.range(0)));
  Overlay overlay(OffscreenContext::Loader());
  RenderScene scene;
  DockingSceneSettings settings;
  settings.mesh_dir = std::string(AVALON_ASSETS_DIR) + "/meshes";
  const DockingSceneIds ids = BuildDockingScene(&scene, settings);
  ViewTargets targets;
  targets.X_W_dsrv = scene.object(ids.dsrv).X_WO;
  targets.X_W_submarine = scene.object(ids.submarine).X_WO;
  DrawOptions options;
  options.show_grid = true;
  options.look.beam_scatter = state.range(2) != 0 ? options.look.beam_scatter : 0.0f;
  options.grid_centre_W = targets.X_W_dsrv.translation();
  InstrumentPanel panel;
  for (int i = 0; i < 200; ++i) panel.depth_history.Push(float(i));
  Frame frame;
  // Warm up outside the timing: llvmpipe compiles each shader variant on first use.
  for (int v = 0; v < kViewModeCount; ++v) {
    renderer.Draw(scene, ComputeCamera(static_cast<ViewMode>(v), targets, OrbitState{}), options,
                  kWidth, kHeight);
    overlay.BeginFrame(kWidth, kHeight, 1.0 / 30.0);
    overlay.Draw(panel, OverlayOptions{}, nullptr);
    overlay.EndFrame();
    context.ReadFrame(&frame);
  }
  int view = 0;
  for (auto _ : state) {
    // Cycle the views so the figure is an average over them.
    const auto mode = static_cast<ViewMode>(view++ % kViewModeCount);
    renderer.Draw(scene, ComputeCamera(mode, targets, OrbitState{}), options, kWidth, kHeight);
    if (state.range(1) != 0) {
      overlay.BeginFrame(kWidth, kHeight, 1.0 / 30.0);
      overlay.Draw(panel, OverlayOptions{}, nullptr);
      overlay.EndFrame();
    }
    context.ReadFrame(&frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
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
