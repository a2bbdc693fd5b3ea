// The operator's instruments: a plain struct the simulation fills each frame, drawn by Overlay.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace avalon {

/// A fixed-capacity ring buffer of samples for a strip chart; never allocates after construction.
class StripChart {
 public:
  static constexpr std::size_t kCapacity = 240;  ///< samples kept (the newest replace the oldest)

  void Push(float value);
  void Clear();
  std::size_t size() const { return size_; }
  /// Sample i, 0 the oldest kept.
  float operator[](std::size_t i) const { return values_[(start() + i) % kCapacity]; }
  /// For ImGui::PlotLines: the raw array and the index of the oldest sample.
  const float* data() const { return values_.data(); }
  int offset() const { return int(start()); }
  float Min() const;
  float Max() const;

 private:
  std::size_t start() const { return size_ < kCapacity ? 0 : next_; }
  std::array<float, kCapacity> values_{};
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

/// A thruster's state for the panel.
struct ThrusterState {
  const char* name = "";  ///< e.g. "Fwd vertical"
  float command = 0;      ///< in [-1, 1]: the commanded fraction of full thrust, signed
};

/// The skirt camera's picture-in-picture (the DSRV's landing CCTV), when shown: where it sits in
/// the frame and the marks the overlay draws over it. Pixels, origin at the frame's top-left, y
/// down. Filled by ComputeSkirtInset (skirt_camera.h).
struct SkirtCameraInset {
  bool shown = false;
  float x = 0, y = 0, width = 0, height = 0;  ///< the inset's top-left corner and size [px]
  /// The hatch seat as the camera sees it (a ring at the seat's centre, of the hatch opening's
  /// radius), if in front of the camera.
  bool seat_visible = false;
  float seat_x = 0, seat_y = 0;  ///< [px] in the frame
  float seat_radius = 0;         ///< [px]
  /// Where the seat's normal points (a small ring): on the crosshair when skirt and seat are
  /// square to each other, off it in the direction and by the size of the tilt.
  bool tilt_visible = false;
  float tilt_x = 0, tilt_y = 0;  ///< [px] in the frame
  float rim_radius = 0;   ///< the skirt rim's opening as it will land, around the crosshair [px]
  double offset = 0;      ///< rim centre to seat centre in the seat plane [m]
  double tilt_deg = 0;    ///< skirt axis to seat normal [deg]
  double rim_height = 0;  ///< rim above the seat face [m]
};

/// A remote entity on the instructor station (--dis-view): what its Entity State PDUs carry, plus
/// what the station itself knows of its Ghost. Angles in degrees (marine convention).
struct RemoteEntityRow {
  std::string marking;      ///< the PDU's marking text
  std::string entity_type;  ///< kind:domain:country:category:subcategory:specific:extra
  double north = 0, east = 0, depth = 0;  ///< dead-reckoned position in this station's NED [m]
  double roll_deg = 0, pitch_deg = 0, heading_deg = 0;
  double speed = 0;            ///< magnitude of the PDU's linear velocity [m/s]
  std::string dead_reckoning;  ///< the PDU's algorithm ("DRM_RVW")
  double since_heard = 0;      ///< since its last PDU arrived [s]
  double ghost_error = 0;      ///< displayed Ghost to its dead-reckoned track [m] (blending)
};

/// The instructor station's rows as (label, value) pairs, in order: only the fields an Entity State
/// PDU carries (marking, entity type, position, attitude, speed, dead-reckoning algorithm) and the
/// station's own Ghost error and time since last heard.
std::vector<std::pair<std::string, std::string>> RemoteEntityFields(const RemoteEntityRow& row);

/// What the instructor station cannot know: no Entity State PDU carries these, so the panel says
/// "unknown" for them instead of showing zeros.
inline constexpr const char* kNotInEntityStatePdu =
    "propulsor, rudder, stern plane, thrusters, ballast, trim, mating state, skirt pressure";

/// Everything the instrument panel shows. Angles in degrees are named so (marine convention:
/// heading 0 north, 90 east; pitch positive bow up; roll positive starboard down).
struct InstrumentPanel {
  double depth = 0;            ///< below the surface [m], positive down
  double altitude = 0;         ///< above the seabed [m]
  double heading_deg = 0;      ///< [deg] in [0, 360)
  double pitch_deg = 0;        ///< [deg]
  double roll_deg = 0;         ///< [deg]
  double speed = 0;            ///< through the water [m/s]
  double propulsor_rpm = 0;    ///< [rpm], negative astern
  double rudder_deg = 0;       ///< propulsor azimuth / rudder angle [deg], positive turns to port
  double stern_plane_deg = 0;  ///< propulsor pitch / stern plane angle [deg], positive nose down
  std::array<ThrusterState, 4> thrusters{
      {{"Fwd transverse", 0}, {"Aft transverse", 0}, {"Fwd vertical", 0}, {"Aft vertical", 0}}};
  double ballast_level = 0;  ///< fraction of the variable ballast tank that is full, [0, 1]
  double ballast_rate = 0;   ///< pump or flood rate setting, fraction of maximum, [0, 1]
  bool ballast_pump_running = false;
  bool sea_valve_open = false;
  std::string mating_state = "approach";  ///< the docking state machine's state name
  double skirt_pressure = 0;              ///< absolute pressure in the mating skirt [Pa]
  double sim_time = 0;                    ///< [s]
  double real_time_factor = 1;            ///< simulated seconds per wall-clock second
  double time_scale = 1;                  ///< the requested time scale
  bool paused = false;
  bool autopilot = false;
  bool current_on = false;
  std::string view_name = "top";
  SkirtCameraInset skirt_camera;  ///< the landing CCTV inset, when shown
  /// Instructor station (--dis-view): show these remote entities instead of the DSRV's own
  /// instruments, which DIS does not carry.
  bool instructor_station = false;
  std::vector<RemoteEntityRow> remote_entities;
  StripChart depth_history;  ///< [m]
  StripChart pitch_history;  ///< [deg]
};

}  // namespace avalon
