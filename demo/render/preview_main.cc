// avalon-render-preview: renders the docking scene in every view to PNGs, offscreen (OSMesa), with
// the instrument overlay, to check the look without the simulation.
//   avalon-render-preview [--out DIR] [--width W] [--height H] [--meshes DIR] [--grid]
//                         [--orbit-video FILE]   (.mp4 or .gif: a 6 s orbit around the DSRV)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/image_io.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/progress_bar.h"
#include "render/renderer.h"
#include "render/video_writer.h"

namespace {

avalon::InstrumentPanel SamplePanel() {
  avalon::InstrumentPanel panel;
  panel.depth = 22.5;
  panel.altitude = 17.5;
  panel.heading_deg = 87.0;
  panel.pitch_deg = -2.5;
  panel.roll_deg = 0.4;
  panel.speed = 0.8;
  panel.propulsor_rpm = 120;
  panel.thrusters[2].command = 0.6f;
  panel.thrusters[3].command = -0.3f;
  panel.ballast_level = 0.42;
  panel.ballast_rate = 0.5;
  panel.ballast_pump_running = true;
  panel.mating_state = "approach";
  panel.skirt_pressure = 320e3;
  panel.sim_time = 42.0;
  panel.real_time_factor = 3.1;
  for (int i = 0; i < 200; ++i) {
    panel.depth_history.Push(float(20.0 + 2.5 * std::sin(0.05 * i)));
    panel.pitch_history.Push(float(-2.5 * std::cos(0.07 * i)));
  }
  return panel;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = ".";
  std::string mesh_dir = std::string(AVALON_ASSETS_DIR) + "/meshes";
  int width = 1280;
  int height = 720;
  bool grid = false;
  std::string orbit_video;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--out") == 0 && has_value) {
      out_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--meshes") == 0 && has_value) {
      mesh_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--width") == 0 && has_value) {
      width = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--height") == 0 && has_value) {
      height = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--orbit-video") == 0 && has_value) {
      orbit_video = argv[++i];
    } else if (std::strcmp(argv[i], "--grid") == 0) {
      grid = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--out DIR] [--width W] [--height H] [--meshes DIR] [--grid] "
                   "[--orbit-video FILE]\n",
                   argv[0]);
      return 2;
    }
  }
  try {
    avalon::OffscreenContext context(width, height);
    avalon::Renderer renderer(avalon::OffscreenContext::Loader());
    avalon::Overlay overlay(avalon::OffscreenContext::Loader());
    avalon::RenderScene scene;
    avalon::DockingSceneSettings settings;
    settings.mesh_dir = mesh_dir;
    bool primitives = false;
    const avalon::DockingSceneIds ids = avalon::BuildDockingScene(&scene, settings, &primitives);
    if (primitives)
      std::fprintf(stderr, "note: some meshes missing in %s; using primitives\n", mesh_dir.c_str());

    avalon::ViewTargets targets;
    targets.X_W_dsrv = scene.object(ids.dsrv).X_WO;
    targets.X_W_submarine = scene.object(ids.submarine).X_WO;
    targets.up_W = scene.up_W();
    avalon::DrawOptions options;
    options.show_grid = grid;
    options.grid_centre_W = targets.X_W_dsrv.translation();
    avalon::InstrumentPanel panel = SamplePanel();
    avalon::Frame frame;
    // The panel is laid out for 720 rows; scale it with the picture.
    avalon::OverlayOptions overlay_options;
    overlay_options.ui_scale = float(height) / 720.0f;
    for (int v = 0; v < avalon::kViewModeCount; ++v) {
      const auto view = static_cast<avalon::ViewMode>(v);
      panel.view_name = avalon::ViewModeName(view);
      const avalon::CameraPose camera = avalon::ComputeCamera(view, targets, avalon::OrbitState{});
      renderer.Draw(scene, camera, options, width, height);
      overlay.BeginFrame(width, height, 1.0 / 30.0);
      overlay.Draw(panel, overlay_options, nullptr);
      overlay.EndFrame();
      context.ReadFrame(&frame);
      const std::string path = out_dir + "/preview_" + avalon::ViewModeName(view) + ".png";
      avalon::WritePng(path, frame);
      std::printf("%s\n", path.c_str());
    }
    if (!orbit_video.empty()) {
      constexpr double kFps = 15.0;
      constexpr int kFrames = 90;
      avalon::VideoWriter video(orbit_video, width, height, kFps);
      avalon::ProgressBar progress(kFrames, std::cerr, 40, avalon::ProgressStyleFor(stderr));
      avalon::OrbitState orbit;
      panel.view_name = "orbit";
      for (int i = 0; i < kFrames; ++i) {
        orbit.azimuth = 2.4 + 2.0 * M_PI * i / kFrames;
        options.time = i / kFps;
        panel.sim_time = 42.0 + i / kFps;
        renderer.Draw(scene, avalon::ComputeCamera(avalon::ViewMode::kOrbit, targets, orbit),
                      options, width, height);
        overlay.BeginFrame(width, height, 1.0 / kFps);
        overlay.Draw(panel, overlay_options, nullptr);
        overlay.EndFrame();
        context.ReadFrame(&frame);
        video.Write(frame);
        progress.Update(i + 1, 0.0);
      }
      video.Close();
      progress.Finish(0.0);
      std::printf("%s\n", video.output().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avalon-render-preview: %s\n", e.what());
    return 1;
  }
  return 0;
}
