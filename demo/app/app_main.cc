// avalon-demo: the DSRV docking demo.
//
// With no display (or --headless) it plays the docking scenario through the scenario runner,
// renders it offscreen (OSMesa) and writes an MP4 (or PNG frames), the telemetry CSV and the
// summary. With a display it opens a window and the operator flies the DSRV (Table 4 controls).
// --dis-send publishes the DSRV and the submarine as DIS Entity State PDUs; --dis-view is an
// instructor station that draws the remote entities it hears. The window records every operator
// input to OUTPUT_DIR/flight_recording.txt; --replay FILE flies a recording again, headless or in
// the window, to the same telemetry bit for bit (avalon/scenario/flight_recording.h).
//
// Exit status: 0 when the scenario's pass/fail criteria hold (or a --dis-view run ended), 1 when
// the scenario fails, 2 for bad input or an output that cannot be written.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <CLI/CLI.hpp>

#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "avalon/error.h"
#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "demo_scene.h"
#include "demo_session.h"
#include "output/safe_output.h"
#include "plots.h"
#include "render/camera.h"
#include "render/collision_overlay.h"
#include "render/controls.h"
#include "render/image_io.h"
#include "render/instruments.h"
#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/progress_bar.h"
#include "render/renderer.h"
#include "render/skirt_camera.h"
#include "render/video_writer.h"
#include "render/window.h"

namespace fs = std::filesystem;

namespace {

// Where the scene's NED origin lies on the Earth for DIS (the sender and the instructor station
// use the same one, so their views line up): Monterey Bay, where the thesis was written.
constexpr avalon::GeodeticOrigin kDisOrigin{36.6, -121.9, 0.0};
// The scenario world's NED axes (runner.h: north +y, east +x, down −z), columns N, E, D in W.
const Eigen::Matrix3d kR_WN = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
// DIS updates go out at this rate of simulated time, whatever the video frame rate.
constexpr double kDisInterval = 1.0 / 30.0;  // [s]
// The default video shows the whole scenario in at most this long (time-lapse when longer).
constexpr double kDefaultVideoLength = 20.0;  // [s]

struct Options {
  std::string scenario;
  std::string output_dir = "avalon-output";
  std::string video_name = "docking.mp4";
  std::string frames_dir;
  int width = 960;
  int height = 540;
  double fps = 30;
  double duration = 0;    // 0: the scenario's
  double time_lapse = 0;  // 0: automatic
  double time_scale = 1;
  std::string view;  // "": side headless (shows the whole approach), chase in the window
  std::vector<double> snapshots;
  bool headless = false;
  bool window = false;
  bool exit_at_end = false;
  bool no_video = false;
  bool grid = false;
  bool show_collision = false;
  bool no_instruments = false;
  bool no_skirt_camera = false;
  float ui_scale = 0;  // 0: by height
  int msaa = 1;
  bool dis_send = false;
  bool dis_view = false;
  std::string dis_address = "127.0.0.1";
  int dis_port = 3000;
  int exercise = 1;
  int dis_max_entities = avalon::DisListenerSettings{}.max_entities;
  bool underwater_look = false;  // --dis-view: the docking demo's look, not the tactical one
  bool quiet = false;
  bool plots = false;
  std::string replay;  // a flight recording to fly again
};

double WallSeconds() {
  using Clock = std::chrono::steady_clock;
  static const Clock::time_point start = Clock::now();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

avalon::UdpSettings DisUdp(const Options& o) {
  avalon::UdpSettings udp;
  udp.destination = o.dis_address;
  udp.destination_port = std::uint16_t(o.dis_port);
  udp.local_port = std::uint16_t(o.dis_port);
  const int first_octet = std::atoi(o.dis_address.c_str());
  const bool ends_255 =
      o.dis_address.size() > 4 && o.dis_address.compare(o.dis_address.size() - 4, 4, ".255") == 0;
  if (first_octet >= 224 && first_octet <= 239) {
    udp.mode = avalon::UdpMode::kMulticast;
  } else if (ends_255) {
    udp.mode = avalon::UdpMode::kBroadcast;
  } else {
    udp.mode = avalon::UdpMode::kUnicast;
  }
  return udp;
}

// The DSRV and the submarine as DIS entities (docs/dis.md).
class DisSender {
 public:
  explicit DisSender(const Options& o) : publisher_(Settings(o)) {
    avalon::DisEntitySettings dsrv;
    dsrv.id = {1, 1, 1};
    dsrv_ = publisher_.AddEntity(dsrv);
    avalon::DisEntitySettings sub;
    sub.id = {1, 1, 2};
    sub.type = avalon::kSubmarineEntityType;
    sub.marking = "SUB-1";
    submarine_ = publisher_.AddEntity(sub);
  }
  void Publish(const avalon::DemoSession& session) {
    publisher_.Publish(dsrv_, session.runner().dsrv_state());
    publisher_.Publish(submarine_, session.SubmarineState());
  }
  void Deactivate(double time) {
    publisher_.Deactivate(dsrv_, time);
    publisher_.Deactivate(submarine_, time);
  }
  std::uint64_t pdus_sent() const { return publisher_.pdus_sent(); }

 private:
  static avalon::DisPublisherSettings Settings(const Options& o) {
    avalon::DisPublisherSettings s;
    s.exercise_id = std::uint8_t(o.exercise);
    s.origin = kDisOrigin;
    s.udp = DisUdp(o);
    s.udp.receive = false;
    return s;
  }
  avalon::DisPublisher publisher_;
  int dsrv_ = 0;
  int submarine_ = 0;
};

avalon::DisListenerSettings ListenerSettings(const Options& o) {
  avalon::DisListenerSettings s;
  s.exercise_id = std::uint8_t(o.exercise);
  s.max_entities = o.dis_max_entities;
  s.origin = kDisOrigin;
  s.udp = DisUdp(o);  // binds 0.0.0.0:port; joins the group when the address is multicast
  s.udp.receive = true;
  return s;
}

// The collision overlay over the session's DSRV and submarine, built the first time it is shown.
void ShowCollision(const avalon::DemoSession& session, avalon::DemoScene* scene, bool visible,
                   std::unique_ptr<avalon::CollisionOverlay>* overlay) {
  if (visible && !*overlay) {
    *overlay = std::make_unique<avalon::CollisionOverlay>(
        &scene->scene(), std::vector<const btCollisionObject*>{session.runner().dsrv_body(),
                                                               session.runner().submarine_body()});
  }
  if (*overlay) (*overlay)->Update(&scene->scene(), session.runner().world(), visible);
}

// One picture of the scene: 3-D view plus the instrument overlay, into the current context.
struct Picture {
  avalon::Renderer& renderer;
  avalon::Overlay& overlay;
  avalon::DemoScene& scene;

  // marks: the skirt camera's marks from the simulation (nullptr: no local DSRV, no inset).
  void Draw(const avalon::UiState& ui, const avalon::OrbitState& orbit,
            avalon::InstrumentPanel& panel, const avalon::SkirtCameraMarks* marks, int width,
            int height, double time, double dt, float ui_scale, bool menu_bar,
            bool overlay_has_input, std::vector<avalon::OperatorCommand>* menu_commands) {
    avalon::ViewTargets targets;
    targets.X_W_dsrv = scene.dsrv_pose();
    targets.X_W_submarine = scene.submarine_pose();
    targets.up_W = scene.scene().up_W();
    if (marks != nullptr) targets.seat_W = marks->seat_W;
    // The instrument panel (about 390 px wide at UI scale 1) covers the left of the picture: the
    // top and side views centre the DSRV in what is left.
    if (ui.instruments) targets.framing_shift_x = std::min(0.35, 390.0 * ui_scale / width);
    avalon::DrawOptions options;
    options.style =
        ui.tactical ? avalon::ShadingStyle::kTactical : avalon::ShadingStyle::kUnderwater;
    options.show_grid = ui.grid;
    options.grid_centre_W = targets.X_W_dsrv.translation();
    options.grid_axis_W = targets.X_W_dsrv.linear().col(0);
    options.time = time;
    renderer.Draw(scene.scene(), avalon::ComputeCamera(ui.view, targets, orbit), options, width,
                  height);
    // The skirt camera during the landing, in the lower-right corner.
    panel.skirt_camera = avalon::SkirtCameraInset{};
    const Eigen::Vector3d rim_W = targets.X_W_dsrv * Eigen::Vector3d(0, 0, avalon::kSkirtRimZ);
    if (marks != nullptr && ui.skirt_camera && avalon::SkirtCameraWanted(rim_W, marks->seat_W)) {
      panel.skirt_camera = avalon::ComputeSkirtInset(targets, *marks, width, height);
      avalon::DrawSkirtCamera(&renderer, &scene.scene(), scene.ids(), targets, options,
                              panel.skirt_camera, height);
    }
    if (!overlay_has_input) overlay.BeginFrame(width, height, dt);
    avalon::OverlayOptions overlay_options;
    overlay_options.instruments = ui.instruments;
    overlay_options.help = ui.help;
    overlay_options.menu_bar = menu_bar;
    overlay_options.ui_scale = ui_scale;
    overlay.Draw(panel, overlay_options, menu_commands);
    overlay.EndFrame();
  }
};

float UiScale(const Options& o, int height) {
  if (o.ui_scale > 0) return o.ui_scale;
  return std::clamp(float(height) / 720.0f, 0.75f, 2.0f);
}

// What the skirt camera marks: the target seat and the mating monitor's offset, tilt and height.
avalon::SkirtCameraMarks SkirtMarks(const avalon::DemoSession& session,
                                    const avalon::DemoScene& scene) {
  avalon::SkirtCameraMarks marks;
  marks.seat_W = session.runner().seat_center_W();
  marks.seat_normal_W = scene.submarine_pose().linear().col(2);  // the mesh frame's up
  const avalon::MatingMonitor& mating = session.runner().mating();
  marks.offset = mating.offset();
  marks.tilt = mating.tilt();
  marks.rim_height = mating.rim_height();
  return marks;
}

// Every output is written under a temporary name and renamed when complete
// (output/safe_output.h): a failure throws OutputError, and main() exits with status 2.
void WriteOutputs(const avalon::ScenarioSummary& summary, const fs::path& summary_path,
                  bool quiet) {
  avalon::OutputFile out(summary_path);
  avalon::WriteSummary(summary, out.stream());
  out.Commit();
  if (!quiet) avalon::WriteSummary(summary, std::cout);
}

// Where a scenario's submarine lies before anything runs (the instructor station's layout): on
// the seabed at its NED position and attitude, in the mesh convention.
Eigen::Isometry3d ScenarioSubmarinePose(const avalon::Scenario& scenario) {
  const avalon::SubmarineSpec& sub = scenario.submarine;
  avalon::Vector3 p_ned = sub.position_ned;
  if (sub.mode == avalon::SubmarineMode::kResting)
    p_ned.z() = scenario.seabed_depth - 0.5 * sub.diameter;
  return avalon::MeshPoseFromSname(kR_WN * avalon::RotationFromEuler(sub.attitude), kR_WN * p_ned);
}

// The scenario headless: simulate, render at the video frame rate, write the outputs.
int RunHeadless(const Options& o, avalon::Scenario scenario, const fs::path& out_dir,
                const avalon::FlightRecording* replay) {
  if (o.duration > 0) scenario.duration = o.duration;
  const double duration = scenario.duration;
  const double seabed_depth = scenario.seabed_depth;
  avalon::DemoSession session(std::move(scenario));
  if (replay != nullptr) session.StartReplay(*replay);
  avalon::OutputFile telemetry(out_dir / "telemetry.csv");
  session.runner().SetTelemetry(&telemetry.stream());
  std::unique_ptr<DisSender> dis;
  if (o.dis_send) dis = std::make_unique<DisSender>(o);

  // Time-lapse: the whole run in at most kDefaultVideoLength of video unless told otherwise.
  const double lapse =
      o.time_lapse > 0 ? o.time_lapse : std::max(1.0, duration / kDefaultVideoLength);
  const double frame_interval = lapse / o.fps;  // simulated seconds between frames
  const bool video = !o.no_video;

  std::unique_ptr<avalon::OffscreenContext> context;
  std::unique_ptr<avalon::Renderer> renderer;
  std::unique_ptr<avalon::Overlay> overlay;
  std::unique_ptr<avalon::DemoScene> scene;
  std::unique_ptr<avalon::VideoWriter> writer;
  avalon::UiState ui;
  ui.view = avalon::ViewMode::kSide;
  if (!o.view.empty()) avalon::ParseViewMode(o.view.c_str(), &ui.view);
  ui.grid = o.grid;
  ui.collision = o.show_collision;
  ui.instruments = !o.no_instruments;
  ui.skirt_camera = !o.no_skirt_camera;
  ui.tactical = o.dis_view && !o.underwater_look;
  std::unique_ptr<avalon::CollisionOverlay> collision;
  std::string video_output;
  if (video) {
    context = std::make_unique<avalon::OffscreenContext>(o.width, o.height);
    renderer = std::make_unique<avalon::Renderer>(avalon::OffscreenContext::Loader(), o.msaa);
    overlay = std::make_unique<avalon::Overlay>(avalon::OffscreenContext::Loader());
    scene = std::make_unique<avalon::DemoScene>(std::string(AVALON_ASSETS_DIR) + "/meshes",
                                                seabed_depth, session.SubmarineMeshPose());
    if (o.frames_dir.empty()) {
      writer = std::make_unique<avalon::VideoWriter>((out_dir / o.video_name).string(), o.width,
                                                     o.height, o.fps);
      video_output = writer->output();
    } else {
      fs::create_directories(o.frames_dir);
      video_output = o.frames_dir;
    }
  }
  avalon::InstrumentPanel panel;
  panel.view_name = avalon::ViewModeName(ui.view);
  panel.time_scale = lapse;
  avalon::Frame frame;
  avalon::ProgressBar progress(duration, std::cerr, 40, avalon::ProgressStyleFor(stderr));
  const double wall_start = WallSeconds();
  std::vector<double> snapshots = o.snapshots;
  std::sort(snapshots.begin(), snapshots.end());
  std::size_t next_snapshot = 0;
  std::vector<std::string> written;

  int frame_index = 0;
  double next_frame = 0;
  double last_frame_wall = wall_start, last_frame_sim = 0;
  const double chunk = std::min(frame_interval, kDisInterval);
  for (;;) {
    const double t = session.runner().time();
    if (dis) {
      dis->Publish(session);
      // DIS peers dead-reckon on their own clocks: keep simulated time at wall time × scale.
      const double ahead = t / o.time_scale - (WallSeconds() - wall_start);
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    if (video && t + 1e-9 >= next_frame) {
      const double wall = WallSeconds();
      session.FillPanel(&panel);
      panel.real_time_factor =
          wall > last_frame_wall ? (t - last_frame_sim) / (wall - last_frame_wall) : 0;
      last_frame_wall = wall;
      last_frame_sim = t;
      scene->Place(session.DsrvMeshPose(), session.SubmarineMeshPose());
      ShowCollision(session, scene.get(), ui.collision, &collision);
      if (const auto X_mother = session.MotherMeshPose()) scene->PlaceMother(*X_mother);
      const avalon::SkirtCameraMarks marks = SkirtMarks(session, *scene);
      Picture{*renderer, *overlay, *scene}.Draw(ui, avalon::OrbitState{}, panel, &marks, o.width,
                                                o.height, t, 1.0 / o.fps, UiScale(o, o.height),
                                                false, false, nullptr);
      context->ReadFrame(&frame);
      if (writer) {
        writer->Write(frame);
      } else {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", frame_index);
        avalon::WritePng((fs::path(o.frames_dir) / name).string(), frame);
      }
      while (next_snapshot < snapshots.size() && snapshots[next_snapshot] <= t + 1e-9) {
        char name[48];
        std::snprintf(name, sizeof name, "snapshot_%06.1fs.png", snapshots[next_snapshot]);
        const fs::path path = out_dir / name;
        avalon::WritePng(path.string(), frame);
        written.push_back(path.string());
        ++next_snapshot;
      }
      ++frame_index;
      next_frame = frame_index * frame_interval;
    }
    if (session.finished()) break;
    session.AdvanceTo(std::min(duration, t + chunk));
    if (!o.quiet) progress.Update(session.runner().time(), WallSeconds() - wall_start);
  }
  if (dis) dis->Deactivate(session.runner().time());
  if (writer) writer->Close();
  const double wall = WallSeconds() - wall_start;
  if (!o.quiet) progress.Finish(wall);
  telemetry.Commit();
  const avalon::ScenarioSummary summary = session.runner().Summary();
  WriteOutputs(summary, out_dir / "summary.txt", o.quiet);
  // A rescue mission also writes its own summary (docs/mission.md), and passes by it.
  bool passed = summary.passed;
  if (const avalon::MissionRunner* mission = session.mission()) {
    const avalon::MissionSummary mission_summary = mission->Summary();
    avalon::OutputFile file((out_dir / "mission.txt").string());
    avalon::WriteMissionSummary(mission_summary, file.stream());
    file.Commit();
    std::cerr << "  mission:   " << (out_dir / "mission.txt").string() << " ("
              << mission_summary.rescued << " of " << mission_summary.crew << " rescued in "
              << mission_summary.trips.size() << " trips)\n";
    passed = mission_summary.passed;
  }
  std::vector<std::string> plots;
  if (o.plots) {
    plots =
        avalon::WritePlots((out_dir / "telemetry.csv").string(), (out_dir / "summary.txt").string(),
                           (out_dir / "plots").string(), summary.name);
  }

  std::cerr << "avalon-demo: simulated " << summary.time << " s in " << wall << " s wall time\n";
  if (video) {
    std::cerr << "  video:     " << video_output << " (" << frame_index << " frames, " << o.width
              << "x" << o.height << " at " << o.fps << " fps, " << lapse << "x time-lapse)\n";
  }
  for (const std::string& path : written) std::cerr << "  snapshot:  " << path << "\n";
  std::cerr << "  telemetry: " << (out_dir / "telemetry.csv").string() << "\n";
  std::cerr << "  summary:   " << (out_dir / "summary.txt").string() << "\n";
  for (const std::string& path : plots) std::cerr << "  plot:      " << path << "\n";
  if (dis) std::cerr << "  DIS:       " << dis->pdus_sent() << " PDUs sent\n";
  return passed ? 0 : 1;
}

// Instructor station, headless: listen for --duration wall seconds and record what arrives.
int RunDisViewHeadless(const Options& o, const avalon::Scenario& scenario,
                       const fs::path& out_dir) {
  const double duration = o.duration > 0 ? o.duration : 30.0;
  avalon::DisListener listener(ListenerSettings(o));
  avalon::OffscreenContext context(o.width, o.height);
  avalon::Renderer renderer(avalon::OffscreenContext::Loader(), o.msaa);
  avalon::Overlay overlay(avalon::OffscreenContext::Loader());
  avalon::DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes", scenario.seabed_depth,
                          ScenarioSubmarinePose(scenario));
  scene.HideVehicles();
  std::unique_ptr<avalon::VideoWriter> writer;
  if (!o.no_video) {
    writer = std::make_unique<avalon::VideoWriter>((out_dir / o.video_name).string(), o.width,
                                                   o.height, o.fps);
  }
  avalon::UiState ui;
  ui.view = avalon::ViewMode::kSide;
  if (!o.view.empty()) avalon::ParseViewMode(o.view.c_str(), &ui.view);
  ui.grid = o.grid;
  ui.instruments = !o.no_instruments;
  ui.skirt_camera = !o.no_skirt_camera;
  ui.tactical = o.dis_view && !o.underwater_look;
  avalon::InstrumentPanel panel;
  panel.view_name = avalon::ViewModeName(ui.view);
  avalon::Frame frame;
  avalon::ProgressBar progress(duration, std::cerr, 40, avalon::ProgressStyleFor(stderr));
  const double start = WallSeconds();
  std::size_t most = 0;
  for (int i = 0;; ++i) {
    const double due = i / o.fps;
    if (due > duration) break;
    const double wait = due - (WallSeconds() - start);
    if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    const double now = WallSeconds() - start;
    listener.Poll(now);
    most = std::max(most, listener.entities().size());
    scene.PlaceRemote(listener.entities(), kR_WN);
    avalon::FillInstructorPanel(listener, now, &panel);
    panel.sim_time = now;
    if (writer) {
      Picture{renderer, overlay, scene}.Draw(ui, avalon::OrbitState{}, panel, nullptr, o.width,
                                             o.height, now, 1.0 / o.fps, UiScale(o, o.height),
                                             false, false, nullptr);
      context.ReadFrame(&frame);
      writer->Write(frame);
    }
    if (!o.quiet) progress.Update(now, now);
  }
  if (writer) writer->Close();
  if (!o.quiet) progress.Finish(WallSeconds() - start);
  const auto& stats = listener.statistics();
  std::cerr << "avalon-demo: instructor station heard " << stats.accepted << " entity states ("
            << stats.malformed << " malformed, " << stats.other_exercise
            << " other exercises); at most " << most << " entities at once\n";
  if (writer) std::cerr << "  video:     " << writer->output() << "\n";
  return 0;
}

// The window: real time (scaled), operator controls, live instruments.
int RunWindow(const Options& o, avalon::Scenario scenario, const fs::path& out_dir,
              const avalon::FlightRecording* replay) {
  if (o.duration > 0) scenario.duration = o.duration;
  const double seabed_depth = scenario.seabed_depth;
  Eigen::Isometry3d X_W_submarine = ScenarioSubmarinePose(scenario);
  std::unique_ptr<avalon::DemoSession> session;
  std::unique_ptr<avalon::DisListener> listener;
  if (o.dis_view) {
    listener = std::make_unique<avalon::DisListener>(ListenerSettings(o));
  } else {
    session = std::make_unique<avalon::DemoSession>(std::move(scenario));
    if (replay != nullptr) session->StartReplay(*replay);
    X_W_submarine = session->SubmarineMeshPose();
  }
  std::optional<avalon::OutputFile> telemetry;
  if (session) {
    telemetry.emplace(out_dir / "telemetry.csv");
    session->runner().SetTelemetry(&telemetry->stream());
  }
  std::unique_ptr<DisSender> dis;
  if (o.dis_send && session) dis = std::make_unique<DisSender>(o);

  avalon::Window window(o.width, o.height, o.dis_view ? "Avalon instructor station" : "Avalon");
  avalon::Renderer renderer(avalon::Window::Loader(), std::max(1, o.msaa));
  avalon::Overlay overlay(avalon::Window::Loader());
  window.AttachOverlay(&overlay);
  avalon::DemoScene scene(std::string(AVALON_ASSETS_DIR) + "/meshes", seabed_depth, X_W_submarine);
  if (listener) scene.HideVehicles();
  avalon::UiState ui;
  ui.view = avalon::ViewMode::kChase;
  if (!o.view.empty()) avalon::ParseViewMode(o.view.c_str(), &ui.view);
  ui.grid = o.grid;
  ui.collision = o.show_collision;
  ui.instruments = !o.no_instruments;
  ui.skirt_camera = !o.no_skirt_camera;
  ui.tactical = o.dis_view && !o.underwater_look;
  ui.time_scale = o.time_scale;
  std::unique_ptr<avalon::CollisionOverlay> collision;
  avalon::InstrumentPanel panel;
  std::vector<avalon::OperatorCommand> menu_commands;
  double last = WallSeconds();
  double rtf = 1.0;
  double next_dis = 0;
  bool reported = false;
  std::optional<avalon::ScenarioSummary> summary;
  while (!window.ShouldClose() && !ui.quit) {
    const double now = WallSeconds();
    const double dt = std::min(0.1, now - last);  // a stalled frame does not jump the simulation
    last = now;
    window.PollEvents(dt);
    std::vector<avalon::OperatorCommand> commands = window.TakeCommands();
    commands.insert(commands.end(), menu_commands.begin(), menu_commands.end());
    menu_commands.clear();
    for (avalon::OperatorCommand c : commands) {
      if (avalon::ApplyUiCommand(c, &ui)) continue;
      if (!session) continue;
      const std::string note = session->ApplyVehicleCommand(c);
      if (!note.empty()) std::cerr << "avalon-demo: " << note << "\n";
    }
    if (session) {
      const double before = session->runner().time();
      if (!ui.paused) session->AdvanceTo(before + dt * ui.time_scale);
      const double advanced = session->runner().time() - before;
      if (dt > 0) rtf += 0.1 * (advanced / dt - rtf);
      if (dis && session->runner().time() >= next_dis) {
        dis->Publish(*session);
        next_dis = session->runner().time() + kDisInterval;
      }
      session->FillPanel(&panel);
      scene.Place(session->DsrvMeshPose(), session->SubmarineMeshPose());
      ShowCollision(*session, &scene, ui.collision, &collision);
      if (const auto X_mother = session->MotherMeshPose()) scene.PlaceMother(*X_mother);
      if (session->finished() && !reported) {
        reported = true;
        summary = session->runner().Summary();
        WriteOutputs(*summary, out_dir / "summary.txt", o.quiet);
        if (o.exit_at_end) break;
      }
    } else {
      listener->Poll(now);
      scene.PlaceRemote(listener->entities(), kR_WN);
      avalon::FillInstructorPanel(*listener, now, &panel);
      panel.sim_time = now;
      rtf = 1.0;
    }
    panel.real_time_factor = rtf;
    panel.time_scale = ui.time_scale;
    panel.paused = ui.paused;
    panel.view_name = avalon::ViewModeName(ui.view);
    int width = 0, height = 0;
    window.FramebufferSize(&width, &height);
    if (width > 0 && height > 0) {
      window.BeginOverlayFrame(&overlay, dt);
      std::optional<avalon::SkirtCameraMarks> marks;
      if (session) marks = SkirtMarks(*session, scene);
      Picture{renderer, overlay, scene}.Draw(ui, window.orbit(), panel, marks ? &*marks : nullptr,
                                             width, height, panel.sim_time, dt, UiScale(o, height),
                                             true, true, &menu_commands);
    }
    window.SwapBuffers();
  }
  if (dis && session) dis->Deactivate(session->runner().time());
  if (!session) return 0;
  telemetry->Commit();
  // The flight recorder: every operator input with its substep (not when replaying one).
  if (!session->replaying()) {
    avalon::OutputFile recording(out_dir / "flight_recording.txt");
    avalon::WriteFlightRecording(session->Recording(o.scenario), recording.stream());
    recording.Commit();
    std::cerr << "avalon-demo: flight recording " << (out_dir / "flight_recording.txt").string()
              << " (replay it with --replay)\n";
  }
  if (!summary) {
    summary = session->runner().Summary();
    WriteOutputs(*summary, out_dir / "summary.txt", o.quiet);
  }
  std::cerr << "avalon-demo: telemetry " << (out_dir / "telemetry.csv").string() << ", summary "
            << (out_dir / "summary.txt").string() << "\n";
  return summary->passed ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // CLI11's range checks let "nan" through (every comparison with NaN is false).
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
          return "not a finite number: " + text;
        }
        return {};
      },
      "FINITE");
  Options o;
  o.scenario = std::string(AVALON_ASSETS_DIR) + "/scenarios/aligned_approach.toml";
  CLI::App app{
      "avalon-demo: a DSRV docks with a sunken submarine (Zehner 1993, now with physics).\n\n"
      "With no display (DISPLAY and WAYLAND_DISPLAY unset) or --headless, plays the docking "
      "scenario through the scenario runner, renders it offscreen (OSMesa) and writes into "
      "--output-dir: the video (MP4 through the ffmpeg program; PNG frames with --frames-dir or "
      "when ffmpeg is missing), telemetry.csv and summary.txt. A scenario longer than 20 s is "
      "time-lapsed so that the whole docking fits in 20 s of video (--time-lapse changes it; "
      "physics always runs at the scenario's fixed substep).\n\n"
      "With a display, opens a window and runs the scenario in real time (time scale with = and "
      "-); the keyboard and a gamepad fly the DSRV (press H for the controls; any vehicle "
      "command takes over from the autopilot, T gives it back).\n\n"
      "Exit status: 0 if the scenario's pass/fail criteria hold, 1 if not, 2 on bad input."};
  app.add_option("--scenario", o.scenario, "scenario file (.toml; docs/docking.md)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--output-dir", o.output_dir, "where the video, telemetry and summary go")
      ->capture_default_str();
  app.add_option("--video", o.video_name,
                 "video file name in the output directory (.mp4, or .gif for an animated GIF)")
      ->capture_default_str();
  app.add_option("--frames-dir", o.frames_dir, "write PNG frames here instead of a video");
  app.add_option("--width", o.width, "frame width [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("--height", o.height, "frame height [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("--fps", o.fps, "video frames per second")
      ->check(finite)
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  app.add_option("--duration", o.duration,
                 "simulate this long [s] (default: the scenario's; --dis-view: listen this long, "
                 "default 30 s)")
      ->check(finite)
      ->check(CLI::PositiveNumber);
  app.add_option("--time-lapse", o.time_lapse,
                 "simulated seconds per second of video (default: fit the run into 20 s)")
      ->check(finite)
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--time-scale", o.time_scale,
                 "window: simulated seconds per wall second at start; with --dis-send headless, "
                 "the pace of the simulation")
      ->check(finite)
      ->check(CLI::Range(1.0 / 16, 64.0))
      ->capture_default_str();
  app.add_option("--view", o.view,
                 "camera: top, side, dsrv, chase or orbit (default: side headless, chase in the "
                 "window)")
      ->check(CLI::IsMember({"top", "side", "dsrv", "chase", "orbit"}));
  app.add_option("--snapshot", o.snapshots,
                 "headless: also save the frame at this simulated time [s] as a PNG (repeatable)")
      ->check(finite)
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--grid", o.grid, "show the thesis's reference grid around the DSRV");
  app.add_flag("--show-collision", o.show_collision,
               "overlay the collision hulls and the live contact points (key F7)");
  app.add_flag("--no-instruments", o.no_instruments, "hide the instrument panel");
  app.add_flag("--no-skirt-camera", o.no_skirt_camera,
               "do not show the skirt camera (the landing CCTV looking down the mating skirt; by "
               "default an inset during the landing; F6 toggles it in the window)");
  app.add_option("--ui-scale", o.ui_scale, "instrument panel scale (default: by frame height)")
      ->check(finite)
      ->check(CLI::Range(0.25, 4.0));
  app.add_option("--msaa", o.msaa, "multisample anti-aliasing samples (1: off; costly headless)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  auto* headless = app.add_flag("--headless", o.headless, "render offscreen even with a display");
  app.add_flag("--window", o.window, "open the window (fails without a display)")
      ->excludes(headless);
  app.add_flag("--exit-at-end", o.exit_at_end, "window: close when the scenario ends");
  app.add_flag("--no-video", o.no_video, "headless: simulate only (telemetry and summary)");
  app.add_flag("--plots", o.plots,
               "headless: also write PNG plots of the run into OUTPUT_DIR/plots (motion, "
               "actuators, mating, with the mating phases shaded; python3-matplotlib)");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar, no summary on stdout");
  app.add_flag("--dis-send", o.dis_send,
               "publish the DSRV and the submarine as DIS 7 Entity State PDUs (UDP); headless "
               "runs are then paced to real time x --time-scale, as DIS peers dead-reckon on "
               "their own clocks");
  auto* dis_view =
      app.add_flag("--dis-view", o.dis_view,
                   "instructor station: simulate nothing, draw the remote entities heard over DIS "
                   "(dead-reckoned) through the same renderer");
  app.add_option("--dis-address", o.dis_address,
                 "DIS destination (unicast host, x.x.x.255 broadcast, or 224-239.x.x.x multicast "
                 "group)")
      ->capture_default_str();
  app.add_option("--dis-port", o.dis_port, "DIS UDP port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option("--exercise", o.exercise, "DIS exercise ID")
      ->check(CLI::Range(1, 255))
      ->capture_default_str();
  app.add_option("--dis-max-entities", o.dis_max_entities,
                 "instructor station: remote entities kept and drawn at once (more are counted "
                 "and dropped)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_flag("--underwater-look", o.underwater_look,
               "instructor station: draw the docking demo's underwater look (floodlights, beams, "
               "fog) instead of the tactical view, at several times the cost of a frame")
      ->needs(dis_view);
  auto* replay_option = app.add_option(
      "--replay", o.replay,
      "fly a flight recording again (a window's OUTPUT_DIR/flight_recording.txt): its scenario, "
      "its operator inputs at their substeps, to the substep where it ended; the telemetry is "
      "the recorded flight's, bit for bit");
  replay_option->check(CLI::ExistingFile);
  replay_option->excludes("--scenario")->excludes("--duration")->excludes(dis_view);
  dis_view->excludes("--dis-send");
  CLI11_PARSE(app, argc, argv);

  try {
    std::optional<avalon::FlightRecording> replay;
    if (!o.replay.empty()) {
      replay = avalon::ReadFlightRecording(o.replay);
      o.scenario = replay->scenario.string();
    }
    avalon::Scenario scenario = avalon::LoadScenario(o.scenario);
    if (replay) avalon::PrepareReplay(*replay, o.replay, &scenario);
    const fs::path out_dir = o.output_dir;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec || !fs::is_directory(out_dir)) {
      std::cerr << "avalon-demo: cannot create the output directory " << out_dir.string() << ": "
                << ec.message() << "\n";
      return 2;
    }
    const bool window = o.window || (!o.headless && avalon::Window::DisplayAvailable());
    const avalon::FlightRecording* flight = replay ? &*replay : nullptr;
    if (window) return RunWindow(o, std::move(scenario), out_dir, flight);
    if (o.dis_view) return RunDisViewHeadless(o, scenario, out_dir);
    return RunHeadless(o, std::move(scenario), out_dir, flight);
  } catch (const avalon::ConfigError& e) {
    std::cerr << "avalon-demo: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "avalon-demo: " << e.what() << "\n";
    return 2;
  }
}
