#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "render/internal/imgui_gl3.h"

namespace avalon {
namespace {

const ImVec4 kOn(0.25f, 0.95f, 0.45f, 1.0f);
const ImVec4 kOff(0.55f, 0.6f, 0.62f, 1.0f);
const ImVec4 kWarn(1.0f, 0.7f, 0.2f, 1.0f);

// A labelled indicator lamp: the thesis's "Ballast Pump Running" / "Sea Valve Open" messages.
void Indicator(const char* on_text, const char* off_text, bool on) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float r = ImGui::GetTextLineHeight() * 0.35f;
  draw->AddCircleFilled(ImVec2(p.x + r + 1, p.y + ImGui::GetTextLineHeight() * 0.5f), r,
                        ImGui::GetColorU32(on ? kOn : ImVec4(0.25f, 0.28f, 0.3f, 1)));
  ImGui::Dummy(ImVec2(2 * r + 4, ImGui::GetTextLineHeight()));
  ImGui::SameLine();
  ImGui::TextColored(on ? kOn : kOff, "%s", on ? on_text : off_text);
}

// A signed bar for a thruster command in [-1, 1], centred at zero.
void SignedBar(const char* label, float value) {
  value = std::isfinite(value) ? std::clamp(value, -1.0f, 1.0f) : 0.0f;
  ImGui::TextUnformatted(label);
  ImGui::SameLine(ImGui::GetFontSize() * 8.5f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetFontSize() * 8.0f;
  const float h = ImGui::GetTextLineHeight();
  draw->AddRectFilled(p, ImVec2(p.x + w, p.y + h),
                      ImGui::GetColorU32(ImVec4(0.1f, 0.14f, 0.16f, 1)));
  const float mid = p.x + 0.5f * w;
  const float end = mid + 0.5f * w * value;
  draw->AddRectFilled(ImVec2(std::min(mid, end), p.y + 2), ImVec2(std::max(mid, end), p.y + h - 2),
                      ImGui::GetColorU32(value == 0 ? kOff : kWarn));
  draw->AddLine(ImVec2(mid, p.y), ImVec2(mid, p.y + h), ImGui::GetColorU32(kOff));
  ImGui::Dummy(ImVec2(w, h));
  ImGui::SameLine();
  ImGui::Text("%+4.0f%%", double(value) * 100.0);
}

void Chart(const char* label, const StripChart& chart, const char* unit) {
  char overlay[48];
  if (chart.size() > 0) {
    std::snprintf(overlay, sizeof(overlay), "%.1f %s", double(chart[chart.size() - 1]), unit);
  } else {
    std::snprintf(overlay, sizeof(overlay), "-");
  }
  const float lo = chart.Min();
  const float hi = chart.Max();
  const float pad = std::max(0.5f, 0.1f * (hi - lo));
  ImGui::PlotLines(label, chart.data(), int(chart.size()), chart.offset(), overlay, lo - pad,
                   hi + pad, ImVec2(ImGui::GetFontSize() * 16.0f, ImGui::GetFontSize() * 3.5f));
}

// A fixed, undecorated, translucent panel at the top-left corner, below `top` [px]; every panel
// of the overlay is one (ImGui::End() follows it whatever it returns).
bool BeginCornerPanel(const char* name, float scale, float top) {
  ImGui::SetNextWindowPos(ImVec2(10 * scale, top + 10 * scale), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoMove;
  return ImGui::Begin(name, nullptr, flags);
}

void DrawInstruments(const InstrumentPanel& p, float scale, float top) {
  if (BeginCornerPanel("Instruments", scale, top)) {
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 1.0f, 1), "DSRV");
    ImGui::SameLine();
    ImGui::TextColored(kOff, "t %.1f s   x%.2f real time%s", p.sim_time, p.real_time_factor,
                       p.paused ? "   PAUSED" : "");
    ImGui::Separator();
    if (ImGui::BeginTable("nav", 4, ImGuiTableFlags_SizingFixedFit)) {
      auto cell = [](const char* name, const char* fmt, double v) {
        ImGui::TableNextColumn();
        ImGui::TextColored(kOff, "%s", name);
        ImGui::TableNextColumn();
        ImGui::Text(fmt, v);
      };
      cell("Depth", "%7.2f m", p.depth);
      cell("Heading", "%6.1f deg", p.heading_deg);
      cell("Altitude", "%7.2f m", p.altitude);
      cell("Pitch", "%+6.1f deg", p.pitch_deg);
      cell("Speed", "%7.2f m/s", p.speed);
      cell("Roll", "%+6.1f deg", p.roll_deg);
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::Text("Propulsor %6.0f rpm  rudder %+5.1f  plane %+5.1f deg", p.propulsor_rpm,
                p.rudder_deg, p.stern_plane_deg);
    for (const ThrusterState& t : p.thrusters) SignedBar(t.name, t.command);
    ImGui::Separator();
    ImGui::Text("Ballast");
    ImGui::SameLine(ImGui::GetFontSize() * 8.5f);
    char level[32];
    std::snprintf(level, sizeof(level), "%.0f%% full", std::clamp(p.ballast_level, 0.0, 1.0) * 100);
    ImGui::ProgressBar(float(std::clamp(p.ballast_level, 0.0, 1.0)),
                       ImVec2(ImGui::GetFontSize() * 8.0f, 0), level);
    ImGui::SameLine();
    ImGui::Text("rate %.0f%%", std::clamp(p.ballast_rate, 0.0, 1.0) * 100);
    Indicator("Ballast Pump Running", "Ballast Pump Stopped", p.ballast_pump_running);
    Indicator("Sea Valve Open", "Sea Valve Shut", p.sea_valve_open);
    ImGui::Separator();
    // A table, not SameLine at a fixed offset: the label column is as wide as its longest label
    // at every UI scale, so "Skirt pressure" never runs into its value.
    if (ImGui::BeginTable("mating", 2, ImGuiTableFlags_SizingFixedFit)) {
      ImGui::TableNextColumn();
      ImGui::TextColored(kOff, "Mating");
      ImGui::TableNextColumn();
      ImGui::TextColored(kWarn, "%s", p.mating_state.c_str());
      ImGui::TableNextColumn();
      ImGui::TextColored(kOff, "Skirt pressure");
      ImGui::TableNextColumn();
      ImGui::Text("%.1f kPa", p.skirt_pressure / 1000.0);
      ImGui::EndTable();
    }
    ImGui::Separator();
    Chart("Depth", p.depth_history, "m");
    Chart("Pitch", p.pitch_history, "deg");
    ImGui::TextColored(kOff, "View: %s   Autopilot: %s   Current: %s   H: help",
                       p.view_name.c_str(), p.autopilot ? "on" : "off",
                       p.current_on ? "on" : "off");
  }
  ImGui::End();
}

// Rows of the instructor station's table in sight at once (the rest scroll).
constexpr int kInstructorRows = 10;

// The instructor station: each remote entity's Entity State fields, nothing DIS did not send.
void DrawInstructorStation(const InstrumentPanel& p, float scale, float top) {
  if (BeginCornerPanel("Instructor station", scale, top)) {
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 1.0f, 1), "INSTRUCTOR STATION");
    ImGui::SameLine();
    ImGui::TextColored(kOff, "t %.1f s   %zu remote", p.sim_time, p.remote_entities.size());
    // One row per entity in a scrolling table of at most kInstructorRows rows: the clipper
    // lays out only the rows in sight, so a thousand entities cost what a dozen do.
    const int rows = int(p.remote_entities.size());
    if (rows > 0) {
      ImGui::Separator();
      const float row_height = ImGui::GetTextLineHeightWithSpacing();
      const float height = row_height * float(std::min(rows, kInstructorRows) + 1) + 4 * scale;
      const ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY |
                                    ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
      const auto header = RemoteEntityFields(p.remote_entities.front());
      if (ImGui::BeginTable("entities", int(header.size()), flags, ImVec2(0, height))) {
        ImGui::TableSetupScrollFreeze(0, 1);
        for (const auto& field : header) ImGui::TableSetupColumn(field.first.c_str());
        ImGui::TableHeadersRow();
        ImGuiListClipper clipper;
        clipper.Begin(rows, row_height);
        while (clipper.Step()) {
          for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            ImGui::TableNextRow();
            for (const auto& field : RemoteEntityFields(p.remote_entities[std::size_t(i)])) {
              ImGui::TableNextColumn();
              ImGui::TextUnformatted(field.second.c_str());
            }
          }
        }
        ImGui::EndTable();
      }
    }
    ImGui::Separator();
    ImGui::TextColored(kOff, "Unknown (not in an Entity State PDU):");
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
    ImGui::TextColored(kOff, "%s", kNotInEntityStatePdu);
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void DrawHelp(float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10 * scale, 10 * scale), ImGuiCond_Always,
                          ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.7f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("Controls (H to close)", nullptr, flags)) {
    if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      ImGui::TableSetupColumn("Key");
      ImGui::TableSetupColumn("Gamepad");
      ImGui::TableSetupColumn("Command");
      ImGui::TableHeadersRow();
      for (const ControlBinding& b : ControlBindings()) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.key_label);
        ImGui::TableNextColumn();
        ImGui::TextColored(kOff, "%s", b.gamepad_label);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.description);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

// The skirt camera's marks over its inset: the skirt's axis as a crosshair, the rim's opening as a
// ring around it, the hatch seat as a ring where the camera sees it (concentric when the offset
// is zero), and a small ring where the seat's normal points (on the crosshair when square).
void DrawSkirtCameraMarks(const SkirtCameraInset& s, float scale) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 a(s.x, s.y), b(s.x + s.width, s.y + s.height);
  const ImVec2 c(s.x + 0.5f * s.width, s.y + 0.5f * s.height);
  const float thick = std::max(1.0f, 1.5f * scale);
  const ImU32 cross = IM_COL32(120, 255, 160, 230);
  const ImU32 seat = IM_COL32(255, 220, 60, 255);
  const ImU32 tilt = IM_COL32(255, 90, 200, 255);
  draw->PushClipRect(a, b, true);
  const float arm = 0.12f * s.height;
  const float gap = 0.025f * s.height;
  draw->AddLine(ImVec2(c.x - arm, c.y), ImVec2(c.x - gap, c.y), cross, thick);
  draw->AddLine(ImVec2(c.x + gap, c.y), ImVec2(c.x + arm, c.y), cross, thick);
  draw->AddLine(ImVec2(c.x, c.y - arm), ImVec2(c.x, c.y - gap), cross, thick);
  draw->AddLine(ImVec2(c.x, c.y + gap), ImVec2(c.x, c.y + arm), cross, thick);
  if (s.rim_radius > 1) draw->AddCircle(c, s.rim_radius, cross, 48, thick);
  if (s.seat_visible && s.seat_radius > 1) {
    draw->AddCircle(ImVec2(s.seat_x, s.seat_y), s.seat_radius, seat, 48, 2 * thick);
  }
  if (s.tilt_visible) {
    const ImVec2 t(s.tilt_x, s.tilt_y);
    draw->AddLine(c, t, tilt, thick);
    draw->AddCircle(t, 0.03f * s.height, tilt, 24, thick);
  }
  char text[128];
  std::snprintf(text, sizeof text, "SKIRT CAMERA\nrim %.2f m  offset %.2f m  tilt %.1f deg",
                s.rim_height, s.offset, s.tilt_deg);
  const ImVec2 at(s.x + 6 * scale, s.y + 4 * scale);
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddRectFilled(ImVec2(at.x - 3, at.y - 1), ImVec2(at.x + size.x + 3, at.y + size.y + 1),
                      IM_COL32(0, 0, 0, 140));
  draw->AddText(at, IM_COL32(220, 255, 230, 255), text);
  draw->PopClipRect();
  draw->AddRect(a, b, IM_COL32(200, 210, 215, 200), 0.0f, 0, thick);
}

void DrawMenus(const InstrumentPanel& p, std::vector<OperatorCommand>* commands) {
  auto item = [commands](const char* label, OperatorCommand command, bool selected) {
    if (ImGui::MenuItem(label, BindingFor(command).key_label, selected) && commands != nullptr) {
      commands->push_back(command);
    }
  };
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("View")) {
    item("Top", OperatorCommand::kViewTop, p.view_name == "top");
    item("Side", OperatorCommand::kViewSide, p.view_name == "side");
    item("DSRV camera", OperatorCommand::kViewDsrv, p.view_name == "dsrv");
    item("Chase", OperatorCommand::kViewChase, p.view_name == "chase");
    item("Free orbit", OperatorCommand::kViewOrbit, p.view_name == "orbit");
    ImGui::Separator();
    item("Reference Grid", OperatorCommand::kGridToggle, false);
    item("Instruments", OperatorCommand::kInstrumentsToggle, false);
    item("Skirt camera", OperatorCommand::kSkirtCameraToggle, p.skirt_camera.shown);
    item("Help", OperatorCommand::kHelpToggle, false);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Environment")) {
    item("Toggle Current", OperatorCommand::kCurrentToggle, p.current_on);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Simulation")) {
    item("Pause", OperatorCommand::kPauseToggle, p.paused);
    item("Faster", OperatorCommand::kTimeScaleUp, false);
    item("Slower", OperatorCommand::kTimeScaleDown, false);
    item("Autopilot", OperatorCommand::kAutopilotToggle, p.autopilot);
    ImGui::Separator();
    item("Quit", OperatorCommand::kQuit, false);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace

Overlay::Overlay(GlProcLoader loader) : gl_(internal::LoadGlApi(loader)) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.Fonts->AddFontDefault();
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.02f, 0.06f, 0.08f, 1.0f);
  style.Colors[ImGuiCol_PlotLines] = ImVec4(0.3f, 0.85f, 1.0f, 1.0f);
  style.Colors[ImGuiCol_PlotHistogram] = ImVec4(0.2f, 0.6f, 0.8f, 1.0f);
  try {
    backend_ = std::make_unique<internal::ImGuiGl3>(gl_);
  } catch (...) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw;
  }
}

Overlay::~Overlay() {
  ImGui::SetCurrentContext(context_);
  if (shutdown_hook_) shutdown_hook_();
  backend_.reset();
  ImGui::DestroyContext(context_);
}

void Overlay::BeginFrame(int width, int height, double dt, bool platform_input) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  width_ = width;
  height_ = height;
  if (!platform_input) {
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DisplayFramebufferScale = ImVec2(1, 1);
  }
  io.DeltaTime = float(std::isfinite(dt) && dt > 1e-6 ? dt : 1.0 / 60.0);
  ImGui::NewFrame();
}

void Overlay::Draw(const InstrumentPanel& panel, const OverlayOptions& options,
                   std::vector<OperatorCommand>* commands) {
  const float scale = options.ui_scale > 0 ? options.ui_scale : 1.0f;
  ImGui::GetIO().FontGlobalScale = scale;
  if (scale != laid_out_scale_) {
    // ImGui sizes auto-resizing windows and tables over the frames after a change and hides or
    // misplaces them meanwhile; lay the overlay out unseen first, so every frame is settled.
    for (int pass = 0; pass < 3; ++pass) {
      DrawContents(panel, options, nullptr);
      ImGui::Render();
      ImGui::NewFrame();
    }
    laid_out_scale_ = scale;
  }
  DrawContents(panel, options, commands);
}

void Overlay::DrawContents(const InstrumentPanel& panel, const OverlayOptions& options,
                           std::vector<OperatorCommand>* commands) {
  const float scale = options.ui_scale > 0 ? options.ui_scale : 1.0f;
  if (options.menu_bar) DrawMenus(panel, commands);
  if (panel.skirt_camera.shown) DrawSkirtCameraMarks(panel.skirt_camera, scale);
  if (options.instruments) {
    const float top = options.menu_bar ? ImGui::GetFrameHeight() : 0.0f;
    if (panel.instructor_station) {
      DrawInstructorStation(panel, scale, top);
    } else {
      DrawInstruments(panel, scale, top);
    }
  }
  if (options.help) DrawHelp(scale);
}

void Overlay::EndFrame() {
  ImGui::Render();
  backend_->Render(ImGui::GetDrawData(), width_, height_);
}

}  // namespace avalon
