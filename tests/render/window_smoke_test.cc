// Window smoke test: opens a GLFW window (under Xvfb in ctest), draws the docking scene with the
// overlay, presents it, and reads back that the picture is not empty. Skips with the reason when
// there is no display.
#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/overlay.h"
#include "render/renderer.h"
#include "render/window.h"

namespace avalon {
namespace {

TEST(RenderWindow, OpensDrawsAndPresentsTheScene) {
  if (!Window::DisplayAvailable()) {
    GTEST_SKIP() << "no display (DISPLAY unset) and not run under xvfb-run: install xvfb";
  }
  Window window(640, 360, "avalon window smoke test", /*vsync=*/false);
  Renderer renderer(Window::Loader(), 1);
  Overlay overlay(Window::Loader());
  window.AttachOverlay(&overlay);
  RenderScene scene;
  const DockingSceneIds ids = BuildDockingScene(&scene, DockingSceneSettings{});
  ViewTargets targets;
  targets.X_W_dsrv = scene.object(ids.dsrv).X_WO;
  targets.X_W_submarine = scene.object(ids.submarine).X_WO;
  InstrumentPanel panel;
  OverlayOptions overlay_options;
  overlay_options.menu_bar = true;
  overlay_options.help = true;
  for (int frame = 0; frame < 3; ++frame) {
    window.PollEvents(1.0 / 60.0);
    int width = 0;
    int height = 0;
    window.FramebufferSize(&width, &height);
    ASSERT_GT(width, 0);
    renderer.Draw(scene, ComputeCamera(ViewMode::kChase, targets, window.orbit()), DrawOptions{},
                  width, height);
    window.BeginOverlayFrame(&overlay, 1.0 / 60.0);
    std::vector<OperatorCommand> commands;
    overlay.Draw(panel, overlay_options, &commands);
    overlay.EndFrame();
    // Read the back buffer before presenting: the water colour is blue-green.
    unsigned char pixel[4] = {0, 0, 0, 0};
    renderer.gl().ReadPixels(width / 2, height / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_GT(int(pixel[1]) + int(pixel[2]), 2 * int(pixel[0])) << "frame " << frame;
    window.SwapBuffers();
  }
  EXPECT_FALSE(window.ShouldClose());
  EXPECT_TRUE(window.TakeCommands().empty());  // no input arrived
}

}  // namespace
}  // namespace avalon
