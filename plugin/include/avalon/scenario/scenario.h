// Scenario files (TOML): a docking or collision test as data. docs/docking.md is the reference;
// assets/scenarios/*.toml are the examples. A scenario gives the seabed depth, the submarine
// (pose with list and trim, resting on the seabed or moving under the thesis's kinematic model),
// the current, the DSRV (vehicle file, start pose, skirt), a timeline of commands and autopilot
// goals, and the pass/fail criteria.
//
// Units in the file are SI except fields whose name ends in `_deg` (degrees). Positions are NED
// [m] from the water's origin on the surface; body-frame points are SNAME (x forward, y starboard,
// z down) from the vehicle's reference point O.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/docking/autopilot.h"
#include "avalon/docking/mating.h"
#include "avalon/docking/submarine_model.h"
#include "avalon/frames.h"
#include "avalon/scenario/mission_settings.h"
#include "avalon/scenario/operator_command.h"
#include "avalon/types.h"
#include "avalon/water.h"

namespace avalon {

/// A rescue-hatch seat on the submarine: a flat disc on the deck.
struct SeatSpec {
  std::string name = "aft";
  /// Centre of the seat face from O [m], submarine S (assets/meshes/features.toml, FLU → FRD).
  Vector3 position = Vector3(-10, 0, -5.18);
  double radius = 0.85;  ///< seat face [m], > skirt rim radius
};

/// How the submarine moves (the file's `mode = "resting"` or `"moving"`).
enum class SubmarineMode {
  kResting,  ///< a static body on the seabed
  kMoving,   ///< a kinematic body under SubmarineModel
};

struct SubmarineSpec {
  SubmarineMode mode = SubmarineMode::kResting;
  /// The collision mesh (`mesh`, relative to the scenario file; empty: none) and where its axes
  /// point (`mesh_axes`, letters as in MeshImport::axes; Avalon's meshes are "FLU" with the
  /// origin at O). With a mesh and no [[submarine.seat]], the seats are the mesh's
  /// [[submarine.hatch_seats]] from `features` (default: features.toml beside the mesh).
  std::filesystem::path mesh;
  int mesh_line = 0;  ///< of `mesh` in the file, for messages
  std::string mesh_axes = "FLU";
  std::filesystem::path features;
  double length = 110.3;    ///< hull [m] (688 class, docs/references.md §3.3)
  double diameter = 10.06;  ///< hull [m] (688 class beam)
  /// Sail box, length/breadth/height [m], and its centre from O [m], S (tools/make_assets).
  Vector3 sail_size = Vector3(13.0, 2.6, 7.0);
  Vector3 sail_position = Vector3(20.5, 0, -7.6);
  Vector3 position_ned = Vector3(0, 0, 0);  ///< O [m]; when resting the depth is set on the bed
  EulerAngles attitude;                     ///< list φ, trim θ, heading ψ [rad]
  SubmarineModelSettings model;             ///< when moving
  double speed = 0;                         ///< initial u when moving [m/s]
  double yaw_rate = 0;                      ///< initial r when moving [rad/s]
  std::vector<SeatSpec> seats{SeatSpec{}};
};

/// The DSRV's collision geometry (primitives: a capsule hull and the skirt rim as a ring of
/// spheres) and its skirt, in S from O. On the meshes its shape is the vehicle file's [geometry]
/// mesh (avalon/vehicle_geometry.h); `mesh` here overrides it (its origin at O).
struct DsrvSpec {
  std::filesystem::path vehicle_file;         ///< the vehicle (model, actuators, geometry)
  bool vehicle_has_geometry = false;          ///< the vehicle file has a [geometry] table
  std::filesystem::path mesh;                 ///< collision mesh override (`mesh`; empty: none)
  int mesh_line = 0;                          ///< of `mesh` in the file, for messages
  std::string mesh_axes = "FLU";              ///< its axes, as SubmarineSpec::mesh_axes
  std::string configuration;                  ///< vehicle configuration, "" = the file's default
  Vector3 position_ned = Vector3(0, 0, 100);  ///< O at start [m]
  EulerAngles attitude;                       ///< at start [rad]
  Vector3 velocity = Vector3::Zero();         ///< at start, over ground [m/s], S
  double hull_length = 15.0;                  ///< [m] (49 ft, docs/references.md §3.1)
  double hull_diameter = 2.4;                 ///< [m] (8 ft)
  Vector3 hull_center = Vector3::Zero();      ///< capsule centre from O [m], S
  Vector3 rim_center = Vector3(0, 0, 1.8);    ///< centre of the rim face [m], S (features.toml)
  Vector3 rim_axis = Vector3(0, 0, 1);        ///< unit, out of the skirt, S
  int rim_spheres = 16;                       ///< spheres that make up the rim, >= 3
  double rim_sphere_radius = 0.04;            ///< [m]
  Vector3 cabin = Vector3(0, 0, 0);           ///< where rescuees sit [m], S
  Vector3 ballast = Vector3(0, 0, 0.5);       ///< variable ballast passed to the submarine [m], S
  /// Water in the vehicle's variable ballast tank at the start [m^3] (`ballast_volume`; the
  /// vehicle file's initial_volume when absent), and its line for messages.
  std::optional<double> ballast_volume;
  int ballast_volume_line = 0;
  double friction = 0.6;
  /// `battery_capacity_kWh`: replaces the vehicle file's [battery] capacity [J] (a deliberately
  /// small battery); 0 keeps the file's.
  double battery_capacity = 0;
};

/// A mating command of the timeline (`action = "dewater"`, `"transfer"` or `"flood"`): the
/// MatingMonitor request of the same name.
enum class MatingAction { kDewater, kTransfer, kFlood };

/// One entry of the timeline, applied at the first substep at or after `time`.
struct TimelineEntry {
  enum class Kind {
    kGoalOff,      ///< autopilot off (manual control)
    kGoalHold,     ///< depth/altitude, heading, speed hold
    kGoalStation,  ///< station keeping
    kGoalLand,     ///< approach and land on `seat`
    kGoalDepart,   ///< lift off the seat
    kThruster,     ///< set an actuator: value in [-1, 1] of its maximum shaft speed
    kTrim,         ///< set a trim system's forward fraction
    kMating,       ///< `action`: dewater, transfer, flood
    kCurrent,      ///< new uniform current
    kSubmarine,    ///< command the moving submarine: speed, yaw_rate
    kOperator,     ///< an operator's command, as from the window's keys: `input`
  };
  double time = 0;
  Kind kind = Kind::kGoalOff;
  int line = 0;  ///< in the file, for messages
  HoldGoal hold;
  Vector3 position_ned = Vector3::Zero();
  double heading = 0;
  std::string seat;            ///< for kGoalLand
  bool match_attitude = true;  ///< kGoalLand: trim to the seat's list and trim (false: level)
  /// kGoalLand: line up across the submarine (its heading + 90°), so that its list becomes the
  /// DSRV's pitch, which a fore-and-aft trim can match.
  bool athwartships = false;
  std::string name;  ///< actuator for kThruster / kTrim
  double value = 0;
  MatingAction action = MatingAction::kDewater;  ///< for kMating
  Vector3 velocity_ned = Vector3::Zero();        ///< for kCurrent
  double speed = 0, yaw_rate = 0;                ///< for kSubmarine
  /// kOperator: a vehicle command (`input = "rudder_left"`, OperatorCommandName's names).
  OperatorCommand operator_command = OperatorCommand::kPropulsorStop;
};

/// Pass/fail: every stated criterion must hold.
struct ScenarioCriteria {
  std::optional<MatingPhase> reach;          ///< this phase must be entered...
  double within = 1e300;                     ///< ...by this time [s]
  std::optional<MatingPhase> avoid;          ///< this phase must never be entered
  std::optional<bool> hard_landing;          ///< the landing must (true) or must not be hard
  std::optional<bool> mating_failure;        ///< the mating must (true) or must not fail
  std::string failure_contains;              ///< the failure reason must contain this
  std::optional<bool> lift_clear;            ///< the DSRV must lift clear of the seat
  std::optional<double> min_clearance;       ///< hull clearance to the submarine stays above [m]
  std::optional<bool> contact;               ///< there must (not) be hull contact with the sub
  std::optional<double> max_rescuees_short;  ///< at most this many rescuees left behind
};

/// What the DSRV and the submarine collide as (`collision`).
enum class CollisionModel {
  /// "meshes": the bodies' OFF meshes (mesh_world.h). The default when the submarine's mesh is
  /// named and the DSRV has one ([dsrv] mesh, or a [geometry] table in its vehicle file).
  kMeshes,
  /// "primitives": a capsule and rim spheres against a capsule, sail box and seat discs. The
  /// default of a file that names no meshes.
  kPrimitives,
};

/// The seabed as a mesh (`[seabed] mesh`, relative to the scenario file), in the world's ENU axes
/// (x east, y north, z up) [m] with its origin `depth` below the water's origin on the surface.
/// Without one the seabed is the flat plane at `depth`. A resting submarine sits on the bed found
/// straight below its O.
struct SeabedMeshSpec {
  enum class Shape {
    kHeightfield,  ///< `shape = "heightfield"`: sampled on a grid (btHeightfieldTerrainShape)
    kBvh,          ///< `shape = "bvh"`: the exact triangles (btBvhTriangleMeshShape)
  };
  std::filesystem::path path;  ///< empty: the flat plane
  int line = 0;                ///< of `mesh` in the file, for messages
  Shape shape = Shape::kHeightfield;
  double spacing = 1.0;  ///< heightfield grid spacing [m], > 0
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;       ///< file it came from
  double duration = 120.0;  ///< [s], > 0
  int substeps_per_second = 240;
  CollisionModel collision = CollisionModel::kPrimitives;
  double telemetry_interval = 0.1;  ///< [s]; 0 = every substep
  double seabed_depth = 150.0;      ///< [m]
  double seabed_friction = 0.8;
  SeabedMeshSpec seabed_mesh;
  WaterSettings water;
  SubmarineSpec submarine;
  /// A second submarine (`[mother]`, the fields of [submarine]): the rescue mission's mother
  /// submarine, moving, on the same mesh as the submarine. Only with `mission`.
  std::optional<SubmarineSpec> mother;
  /// The rescue mission (`[mission]`), run by MissionRunner (avalon/scenario/mission.h).
  std::optional<MissionSettings> mission;
  DsrvSpec dsrv;
  MatingSettings mating;
  AutopilotSettings autopilot;
  std::vector<TimelineEntry> timeline;  ///< sorted by time, file order among equal times
  ScenarioCriteria criteria;
};

/// Reads a scenario file. Throws ConfigError naming file, line and field for a syntax error, an
/// unknown field, a wrong type, a value out of range, an unknown goal or phase name, or a seat
/// name that the submarine does not have.
Scenario LoadScenario(const std::filesystem::path& path);
/// The same from text; relative paths resolve against `directory`.
Scenario ParseScenario(std::string_view toml_text, std::string_view source_name,
                       const std::filesystem::path& directory = {});

/// The phase of a name as the file and telemetry write it ("SEALED"); nullopt if unknown.
std::optional<MatingPhase> ParseMatingPhase(std::string_view name);

}  // namespace avalon
