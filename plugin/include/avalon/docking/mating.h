// Mating: the DSRV's skirt rim on a submarine's rescue-hatch seat, and the seal's physics.
//
// The phases follow the real procedure (docs/references.md §3.1):
//   FREE → CONTACT → SEATED → DEWATERING → SEALED → TRANSFER → FLOODING → RELEASED.
// - CONTACT: the rim touches the seat (Bullet contact points between rim and seat shapes). The
//   rim's approach speed along the seat normal just before contact is the landing speed; above
//   `hard_landing_speed` the landing is flagged hard, with the contact impulse.
// - SEATED: skirt axis and seat normal agree within `tilt_tolerance`, the rim centre lies within
//   `offset_tolerance` of the seat centre, both held for `seat_hold_time`.
// - DEWATERING: the pump draws water out of the skirt while water leaks in through the gap
//   between rim and seat as through an orifice, Q = C_d · A_gap · √(2ΔP/ρ). The gap comes from
//   the geometry (tilt × radius, and the rim's lift above the height it seated at, less what the
//   gasket takes up) plus any gap the scenario imposes, so a badly seated skirt cannot be
//   dewatered, and the monitor says why.
// - SEALED: the skirt is dry at one atmosphere; the sea's pressure difference ΔP over the skirt
//   area holds the DSRV on the seat, less the dry skirt's buoyancy: ΔP·A − ρgV_dry (SkirtHoldDown
//   applies ΔP·A through the contact, only while there is one). A rim that lifts opens the gap;
//   the leak refills the skirt and ΔP collapses through the orifice law. From DEWATERING to
//   FLOODING, a rim without contact for `contact_loss_time` has lost the seal: the skirt is open
//   to the sea, ΔP = 0, and the mating has failed (back to FREE).
// - TRANSFER: hatches open; rescuees move from the submarine into the DSRV, and the same mass of
//   variable ballast goes the other way, as the real DSRV did.
// - FLOODING: a valve lets sea water back into the skirt until ΔP is gone.
// - RELEASED: no hold-down; the DSRV may lift off.
// Every transition is recorded with its time and reason.
//
// Vectors in MatingGeometry are in the world frame W; pressures are gauge [Pa].
#pragma once

#include <array>
#include <cstdarg>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon {

enum class MatingPhase : int {
  kFree = 0,
  kContact,
  kSeated,
  kDewatering,
  kSealed,
  kTransfer,
  kFlooding,
  kReleased,
};
constexpr int kMatingPhaseCount = 8;

/// "FREE", "CONTACT", ... as in the docs and the telemetry.
std::string_view MatingPhaseName(MatingPhase phase);

struct SkirtSettings {
  /// Radius of the rim's sealing face [m]. ~53 in clear diameter (docs/references.md §3.1, low
  /// confidence) gives 0.675 m.
  double rim_radius = 0.675;
  /// Water the skirt holds when flooded [m^3] (a 1.35 m bore, about 0.85 m deep).
  double volume = 1.2;
  /// Dewatering pump capacity [m^3/s].
  double pump_rate = 0.04;
  /// Time constant of the pump drawing the skirt's pressure down [s], > 0.
  double pump_time_constant = 1.0;
  /// Discharge coefficient of the rim gap and of the flood valve (sharp-edged orifice).
  double discharge_coefficient = 0.61;
  /// Local gaps up to this size are taken up by the compressed gasket [m].
  double gasket_compliance = 0.01;
  /// Leak gap that remains under a perfectly seated gasket [m].
  double residual_gap = 2e-5;
  /// Flow area of the flood valve [m^2].
  double flood_valve_area = 5e-4;
};

struct MatingSettings {
  SkirtSettings skirt;
  double tilt_tolerance = 0.0087;    ///< skirt axis to seat normal [rad] (0.5°)
  double offset_tolerance = 0.10;    ///< rim centre to seat centre, in the seat plane [m]
  double seat_hold_time = 2.0;       ///< alignment held this long before SEATED [s]
  double contact_loss_time = 0.5;    ///< CONTACT ends after this long without contact [s]
  double hard_landing_speed = 0.3;   ///< normal approach speed above which a landing is hard [m/s]
  double seat_timeout = 60.0;        ///< in CONTACT this long without seating: report why [s]
  double dewater_stall_time = 15.0;  ///< ΔP held short of the sea's this long: dewatering fails [s]
  double imposed_gap = 0.0;          ///< extra rim gap (debris, damaged seat face) [m], >= 0
  double seal_loss_fraction = 0.25;  ///< SEALED skirt refilled to this fraction: seal lost
  /// Run the procedure by itself: dewater once seated, open hatches, transfer, flood, release.
  bool automatic = true;
  double hatch_time = 20.0;        ///< SEALED to TRANSFER: drain the trunk, open hatches [s]
  int rescuees = 24;               ///< people to take off (DSRV capacity 24), [0, 1000]
  double rescuee_mass = 80.0;      ///< each [kg]
  double transfer_interval = 5.0;  ///< one person through the hatch every [s]
  double clear_height = 0.5;       ///< rim this far above the seat counts as lifted clear [m]
  /// Most variable ballast water passed the other way [kg], >= 0: the real DSRV's 1,905 kg
  /// (docs/references.md §3.1). Rescuees beyond it are not compensated.
  double ballast_limit = 1905.0;
  /// TRANSFER takes rescuees out of the DSRV (to a mother submarine), one every
  /// `transfer_interval`, until none are aboard, and the ballast water comes back with them.
  bool offload = false;
};

/// A setting outside its range: `field` as MatingSettings names it ("rescuees",
/// "skirt.rim_radius"), `message` what it must be ("must be in [0, 1000]").
struct SettingProblem {
  std::string field;
  std::string message;
};

/// The first field of `settings` outside its range, or nullopt. This is the one statement of the
/// mating limits: MatingMonitor's constructor throws on it, and the scenario reader reports it at
/// the file's line and field.
std::optional<SettingProblem> CheckMatingSettings(const MatingSettings& settings);

/// What the monitor reads each substep, in W.
struct MatingGeometry {
  Vector3 rim_center = Vector3::Zero();    ///< centre of the rim's sealing face [m]
  Vector3 rim_axis = -Vector3::UnitZ();    ///< unit, out of the skirt (towards the seat)
  Vector3 seat_center = Vector3::Zero();   ///< centre of the seat face [m]
  Vector3 seat_normal = Vector3::UnitZ();  ///< unit, out of the seat face (towards the DSRV)
  Vector3 rim_velocity = Vector3::Zero();  ///< of the rim centre relative to the seat [m/s]
  int contact_points = 0;                  ///< rim–seat contact points this substep
  double contact_impulse = 0;              ///< sum of their normal impulses this substep [N·s]
  double sea_pressure = 0;                 ///< gauge pressure at the seat [Pa], >= 0
  double seat_radius = 0;  ///< outer radius of the seat face [m]; 0: unbounded (no edge to leave)
  double water_density = 1025.0;  ///< [kg/m^3]
  double gravity = 9.80665;       ///< magnitude of the water's gravity [m/s^2]
};

/// One entry of the log: a phase change, or a notable event within a phase (from == to).
struct MatingEvent {
  double time = 0;  ///< [s]
  MatingPhase from = MatingPhase::kFree;
  MatingPhase to = MatingPhase::kFree;
  std::array<char, 240> reason{};  ///< NUL-terminated; fixed size so logging does not allocate

  std::string_view Reason() const { return std::string_view(reason.data()); }
};

/// The skirt's water and pressure (the dewatering, seal and flooding physics).
struct SkirtSealState {
  double water_volume = 0;         ///< water in the skirt [m^3]
  double pressure_difference = 0;  ///< sea minus skirt pressure ΔP [Pa], >= 0
  double mean_gap = 0;             ///< mean gap between rim and seat [m]
  double leak_rate = 0;            ///< inflow through the gap [m^3/s]
  double pump_rate = 0;            ///< outflow through the pump [m^3/s]
  double flood_rate = 0;           ///< inflow through the flood valve [m^3/s]
};

/// Fraction [0, 1] of a rim circle of radius `rim_radius` whose centre lies `offset` from the
/// centre of a seat face of radius `seat_radius` that is beyond the face's edge, over nothing it
/// can seal on: the points at angle φ from the offset's direction with d² + R² + 2dR cos φ > S²,
/// i.e. cos φ > (S² − d² − R²)/(2dR), a fraction acos(·)/π. 0 for seat_radius <= 0 (unbounded).
double RimOverhang(double rim_radius, double offset, double seat_radius);

/// Mean gap around the rim [m]: the rim of radius R tilted by `tilt` on a flat seat touches on one
/// side and stands R·sin(tilt)·(1 + cos φ) off it at angle φ; the gasket takes up `compliance` of
/// every local gap; `imposed` and `residual` add everywhere.
/// `lift` (>= 0) is the rim's height above the height it seated at, added to every local gap
/// before the gasket takes its share.
double MeanRimGap(double rim_radius, double tilt, double compliance, double imposed,
                  double residual, double lift = 0);
/// Orifice flow Q = C_d · A · √(2ΔP/ρ) [m^3/s] (0 for ΔP <= 0).
double OrificeFlow(double discharge_coefficient, double area, double pressure_difference,
                   double density);

class MatingMonitor {
 public:
  /// Throws std::invalid_argument naming the field for a setting outside its range
  /// (CheckMatingSettings).
  explicit MatingMonitor(const MatingSettings& settings);

  /// Advances the monitor by dt [s] at time `time` [s] (the end of the substep). Never throws
  /// or allocates (the event log holds a fixed number of entries; later ones are dropped).
  void Update(double time, double dt, const MatingGeometry& geometry);

  /// Starts the next mating of a mission at FREE, with `rescuees_aboard` people already in the
  /// DSRV (from the last one): the phases, timers, results and log start afresh. Throws
  /// std::invalid_argument as the constructor does, or for a negative count.
  void Restart(const MatingSettings& settings, int rescuees_aboard);

  // Commands, for manual operation (MatingSettings::automatic = false) or to abort.
  // Each returns false, with the reason in the log, if the phase does not allow it.
  bool RequestDewater(double time);
  bool RequestTransfer(double time);
  bool RequestFlood(double time);

  MatingPhase phase() const { return phase_; }
  const MatingSettings& settings() const { return settings_; }
  const SkirtSealState& seal() const { return seal_; }
  /// Net hold-down force on the DSRV [N], >= 0: ΔP·πR² − ρ g V_dry, the pressure force less the
  /// buoyancy of the skirt's dry part (along the rim axis for a level seat).
  double HoldDownForce() const;
  /// The pressure part alone, ΔP·πR² [N], >= 0.
  double PressureForce() const { return seal_.pressure_difference * skirt_area_; }
  /// Air in the skirt, V_skirt − V_water [m^3], >= 0.
  double dry_volume() const { return settings_.skirt.volume - seal_.water_volume; }
  /// The rim touched the seat in the last update.
  bool in_contact() const { return in_contact_; }
  /// Rim height above the height it seated at [m], >= 0 (0 before SEATED).
  double lift() const;
  double water_density() const { return density_; }  ///< of the last update [kg/m^3]
  double skirt_area() const { return skirt_area_; }

  // Measured geometry of the last update.
  double tilt() const { return tilt_; }          ///< [rad]
  double offset() const { return offset_; }      ///< [m]
  double rim_height() const { return height_; }  ///< rim centre above the seat face [m]

  // Results.
  bool landed() const { return landed_; }
  double landing_speed() const { return landing_speed_; }  ///< normal approach speed [m/s]
  bool hard_landing() const { return hard_landing_; }
  double landing_impulse() const { return landing_impulse_; }  ///< peak in the first second [N·s]
  double peak_impulse() const { return peak_impulse_; }        ///< peak of any substep [N·s]
  bool failed() const { return failed_; }
  std::string_view failure() const { return std::string_view(failure_.data()); }
  bool lifted_clear() const { return lifted_clear_; }
  int rescuees_aboard() const { return rescuees_aboard_; }
  /// Mass moved into the DSRV (rescuees) and out of it (ballast) so far [kg].
  double transferred_mass() const { return rescuees_aboard_ * settings_.rescuee_mass; }
  /// Variable ballast water passed out for them [kg]: the transferred mass, up to ballast_limit.
  double ballast_passed() const;
  /// Time of the first entry into each phase [s], or a negative number if never entered.
  double phase_time(MatingPhase phase) const { return phase_time_[int(phase)]; }
  const std::vector<MatingEvent>& events() const { return events_; }
  /// Events beyond the log's capacity.
  int dropped_events() const { return dropped_events_; }

  static constexpr int kMaxEvents = 64;

 private:
  /// Takes `log` as the event log's storage (emptied; reserved to kMaxEvents if smaller).
  MatingMonitor(const MatingSettings& settings, std::vector<MatingEvent>&& log);
  void Enter(double time, MatingPhase to, const char* format, ...);
  void Note(double time, const char* format, ...);
  void Fail(double time, MatingPhase to, const char* format, ...);
  void Log(double time, MatingPhase to, const char* format, va_list args);
  bool Aligned() const;
  double Gap() const;
  void StepSeal(double dt, const MatingGeometry& geometry);
  /// From DEWATERING to FLOODING: true (and the seal lost, back to FREE) once the rim has had no
  /// contact for contact_loss_time.
  bool SealLostForWantOfContact(double time, bool contact);

  MatingSettings settings_;
  double skirt_area_;
  MatingPhase phase_ = MatingPhase::kFree;
  double phase_entered_ = 0;
  SkirtSealState seal_;
  std::vector<MatingEvent> events_;
  int dropped_events_ = 0;
  std::array<double, kMatingPhaseCount> phase_time_;

  // Measured each update.
  double tilt_ = 0, offset_ = 0, height_ = 0, seat_radius_ = 0;
  bool in_contact_ = false;
  double seated_height_ = 0;  ///< lowest rim height since SEATED [m]
  bool has_seated_height_ = false;
  double density_ = 1025.0, gravity_ = 9.80665;
  double approach_speed_ = 0;  ///< of the last substep without contact [m/s]
  // Timers [s].
  double aligned_since_ = -1;
  double contact_lost_since_ = -1;
  double stall_since_ = -1;
  double next_transfer_ = 0;
  bool seat_timeout_reported_ = false;
  bool dewater_requested_ = false;
  bool transfer_requested_ = false;
  bool flood_requested_ = false;

  bool landed_ = false;
  double landing_speed_ = 0;
  double landing_time_ = 0;
  bool hard_landing_ = false;
  double landing_impulse_ = 0;
  double peak_impulse_ = 0;
  bool failed_ = false;
  std::array<char, 240> failure_{};
  bool lifted_clear_ = false;
  int rescuees_aboard_ = 0;
};

/// The seal's hold-down force as an effector on the DSRV: ΔP·A along the rim axis at the rim
/// centre, through EffectorOutput::contact_wrench so the contact with the seat returns it in full,
/// and only while the rim touches the seat (without the contact nothing would return it: work from
/// nothing); and the dry skirt's buoyancy −ρ V_dry g at the skirt's centroid, an ordinary force.
/// Also carries the transferred mass: rescuees at `cabin_S`, and as much variable ballast water
/// (MatingMonitor::ballast_passed, at most ballast_limit) passed out of the tank at `ballast_S`
/// (part of the dry mass), a negative point mass there.
class SkirtHoldDown final : public Effector {
 public:
  /// @param rim_center_S, rim_axis_S the rim's centre [m] and unit axis out of the skirt, S.
  SkirtHoldDown(const MatingMonitor& monitor, const Vector3& rim_center_S,
                const Vector3& rim_axis_S, const Vector3& cabin_S, const Vector3& ballast_S);
  std::string_view name() const override { return "skirt_hold_down"; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  const MatingMonitor& monitor_;
  Vector3 rim_center_S_, rim_axis_S_, cabin_S_, ballast_S_;
};

}  // namespace avalon
