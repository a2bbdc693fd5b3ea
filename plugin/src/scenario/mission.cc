#include "avalon/scenario/mission.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ostream>
#include <utility>

#include <btBulletDynamicsCommon.h>

#include "avalon/error.h"
#include "avalon/power/battery.h"
#include "avalon/water.h"

namespace avalon {
namespace {

// The rim starts this far above the mother's seat face [m]: clear of it, so that the start is not
// a penetration, and close enough that it settles on the seat in the first substeps.
constexpr double kStartRimGap = 0.01;
// The DSRV has lifted off once its rim is this far above the seat [m] (the hover point is the
// autopilot's standoff above it).
constexpr double kLiftedOff = 2.0;

const SeatSpec& Seat(const Scenario& sc, const std::string& name) {
  for (const SeatSpec& s : sc.submarine.seats) {
    if (s.name == name) return s;
  }
  return sc.submarine.seats.front();  // the reader has checked the name
}

}  // namespace

std::string_view MissionPhaseName(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kSeal:
      return "seal";
    case MissionPhase::kDrainTrunk:
      return "drain trunk";
    case MissionPhase::kOpenHatches:
      return "open hatches";
    case MissionPhase::kTransfer:
      return "transfer";
    case MissionPhase::kCloseHatches:
      return "close hatches";
    case MissionPhase::kFloodSkirt:
      return "flood skirt";
    case MissionPhase::kLiftOff:
      return "lift off";
    case MissionPhase::kTransit:
      return "transit";
    case MissionPhase::kApproach:
      return "approach";
    case MissionPhase::kLand:
      return "land";
    case MissionPhase::kDone:
      return "done";
    case MissionPhase::kFailed:
      return "failed";
  }
  return "?";
}

Scenario MissionStart(Scenario scenario) {
  if (!scenario.mission || !scenario.mother) {
    throw ConfigError(scenario.source, 0, "mission", "the scenario has no [mission] and [mother]");
  }
  // The DSRV rides on the mother's seat: level with it, heading as it heads, its rim centre
  // kStartRimGap above the seat centre, moving with it.
  const SubmarineSpec& mother = *scenario.mother;
  const Matrix3 R_NM = RotationFromEuler(mother.attitude);
  const SeatSpec& seat = Seat(scenario, scenario.mission->mother_seat);
  const Vector3 seat_ned = mother.position_ned + R_NM * seat.position;
  const Vector3 up_ned = R_NM * Vector3(0, 0, -1);
  DsrvSpec& d = scenario.dsrv;
  d.attitude = mother.attitude;
  d.position_ned = seat_ned + kStartRimGap * up_ned - R_NM * d.rim_center;
  d.velocity = Vector3(mother.speed, 0, 0);
  return scenario;
}

MissionRunner::MissionRunner(Scenario scenario)
    : owned_(std::make_unique<ScenarioRunner>(MissionStart(std::move(scenario)))) {
  runner_ = owned_.get();
  Start();
}

MissionRunner::MissionRunner(ScenarioRunner& runner) : runner_(&runner) {
  if (!runner.scenario().mission || !runner.has_mother()) {
    throw ConfigError(runner.scenario().source, 0, "mission",
                      "the scenario has no [mission] and [mother]");
  }
  Start();
}

void MissionRunner::Start() {
  settings_ = *runner_->scenario().mission;

  // The commands the mission gives, built once (Step does not allocate).
  hold_.kind = TimelineEntry::Kind::kGoalHold;
  land_.kind = TimelineEntry::Kind::kGoalLand;
  depart_.kind = TimelineEntry::Kind::kGoalDepart;
  off_.kind = TimelineEntry::Kind::kGoalOff;
  dewater_.kind = transfer_.kind = flood_.kind = TimelineEntry::Kind::kMating;
  dewater_.action = MatingAction::kDewater;
  transfer_.action = MatingAction::kTransfer;
  flood_.action = MatingAction::kFlood;

  const int planned = (settings_.crew + settings_.capacity - 1) / settings_.capacity;
  trips_.resize(size_t(planned));
  for (int i = 0; i < planned; ++i) {
    trips_[size_t(i)].number = i + 1;
    trips_[size_t(i)].legs.reserve(32);
  }
  events_.reserve(kMaxEvents);

  // The start: autopilot off, the rim on the mother's seat, the mother stopped.
  runner_->SetTargetMother(true);
  StartMating(true);
  runner_->Command(off_);
  runner_->CommandMother(0, 0);
  imbalance_at_start_ = Imbalance();
  Enter(MissionPhase::kSeal, "on the mother's %s seat: seat and dewater the skirt (mated start)",
        settings_.mother_seat.c_str());
}

MissionRunner::~MissionRunner() = default;

void MissionRunner::Log(const char* format, ...) {
  if (int(events_.size()) >= kMaxEvents) {
    ++dropped_events_;
    return;
  }
  MissionEvent e;
  e.time = runner_->time();
  e.trip = trip_;
  e.phase = phase_;
  e.at_mother = runner_->target_is_mother();
  va_list args;
  va_start(args, format);
  std::vsnprintf(e.reason.data(), e.reason.size(), format, args);
  va_end(args);
  events_.push_back(e);  // within the reserved capacity
}

void MissionRunner::Enter(MissionPhase phase, const char* format, ...) {
  const double now = runner_->time();
  // The phase that ends goes into the trip's record.
  if (phase_trip_ >= 1 && phase_trip_ <= int(trips_.size()) && phase_ != MissionPhase::kDone &&
      phase_ != MissionPhase::kFailed) {
    std::vector<MissionLeg>& legs = trips_[size_t(phase_trip_ - 1)].legs;
    if (legs.size() < legs.capacity()) {
      legs.push_back({phase_, phase_at_mother_, phase_start_, now - phase_start_});
    }
  }
  phase_ = phase;
  phase_start_ = now;
  phase_at_mother_ = runner_->target_is_mother();
  phase_trip_ = trip_;
  complete_since_ = -1;
  if (int(events_.size()) >= kMaxEvents) {
    ++dropped_events_;
    return;
  }
  MissionEvent e;
  e.time = now;
  e.trip = trip_;
  e.phase = phase;
  e.at_mother = runner_->target_is_mother();
  va_list args;
  va_start(args, format);
  std::vsnprintf(e.reason.data(), e.reason.size(), format, args);
  va_end(args);
  events_.push_back(e);
}

void MissionRunner::Fail(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(failure_.data(), failure_.size(), format, args);
  va_end(args);
  Enter(MissionPhase::kFailed, "%s", failure_.data());
}

void MissionRunner::StartMating(bool at_mother) {
  MatingSettings m = runner_->scenario().mating;
  // The mission works the procedure step by step.
  m.automatic = false;
  m.offload = at_mother;
  m.rescuees = at_mother ? 0 : to_pick_up_;
  runner_->RestartMating(m);
  mating_events_seen_ = 0;
  dewater_requested_ = false;
}

double MissionRunner::Imbalance() const {
  const VehicleState& s = runner_->dsrv_state();
  const double buoyancy_mass = runner_->water().density() * s.submerged_volume;
  return (s.mass - buoyancy_mass) / buoyancy_mass;
}

Vector3 MissionRunner::AimPoint() const {
  // Astern of the target's seat along its heading, and above it.
  const bool mother = runner_->target_is_mother();
  const BodyPose X = mother ? runner_->mother_pose() : runner_->submarine_pose();
  const SeatSpec& seat =
      Seat(runner_->scenario(), mother ? settings_.mother_seat : settings_.rescue_seat);
  const NedFrame& ned = runner_->water().ned();
  const Vector3 center = ned.PositionNed(X.p_W + X.R_WB * seat.position);
  const double heading =
      mother ? runner_->mother().motion().attitude.yaw : runner_->submarine().motion().attitude.yaw;
  const Vector3 ahead(std::cos(heading), std::sin(heading), 0);
  return center - settings_.aim_astern * ahead - Vector3(0, 0, settings_.aim_height);
}

void MissionRunner::Aim(double depth, double speed) {
  const VehicleState& s = runner_->dsrv_state();
  const Vector3 to = AimPoint() - s.position_ned;
  hold_.hold.vertical = VerticalReference::kDepth;
  hold_.hold.depth = depth;
  hold_.hold.hold_heading = true;
  hold_.hold.heading = std::atan2(to.y(), to.x());
  hold_.hold.hold_speed = true;
  hold_.hold.speed = speed;
  runner_->Command(hold_);
}

void MissionRunner::BeginTrip() {
  if (trip_ >= int(trips_.size())) return;  // cannot happen: the trips are planned to fit
  ++trip_;
  MissionTrip& t = trips_[size_t(trip_ - 1)];
  t.start = runner_->time();
  trip_energy_start_ = runner_->shaft_energy();
  if (const Battery* b = runner_->battery()) trip_battery_start_ = b->drawn().total();
  peak_impulse_ = 0;
  to_pick_up_ = std::min(settings_.capacity, settings_.crew - rescued_);
}

void MissionRunner::EndTrip() {
  MissionTrip& t = trips_[size_t(trip_ - 1)];
  t.end = runner_->time();
  t.shaft_energy = runner_->shaft_energy() - trip_energy_start_;
  if (const Battery* b = runner_->battery()) {
    t.battery_energy = b->drawn().total() - trip_battery_start_;
    t.state_of_charge = b->state_of_charge();
  }
  t.peak_contact_impulse = peak_impulse_;
}

void MissionRunner::Decide() {
  ScenarioRunner& r = *runner_;
  const MatingMonitor& mm = r.mating();
  const double now = r.time();
  const double in_phase = now - phase_start_;
  const bool mother = r.target_is_mother();
  const char* where = mother ? "mother" : "disabled submarine";

  // The mating monitor's own log, into the mission's.
  while (mating_events_seen_ < mm.events().size()) {
    const MatingEvent& e = mm.events()[mating_events_seen_++];
    Log("mating %s -> %s: %s", MatingPhaseName(e.from).data(), MatingPhaseName(e.to).data(),
        e.reason.data());
  }
  if (mm.failed()) {
    Fail("mating with the %s failed: %s", where, mm.failure().data());
    return;
  }
  if (const Battery* b = r.battery(); b && b->flat()) {
    const EnergyUse& d = b->drawn();
    Fail(
        "battery flat at %.0f s in %s (trip %d, %d of %d rescued): %.1f kWh drawn, propulsion "
        "%.1f, thrusters %.1f, pumps %.1f, hotel %.1f, skirt pump %.1f kWh",
        b->flat_time(), MissionPhaseName(phase_).data(), trip_, rescued_, settings_.crew,
        d.total() / 3.6e6, d.propulsion / 3.6e6, d.thrusters / 3.6e6, d.pumps / 3.6e6,
        d.hotel / 3.6e6, d.external / 3.6e6);
    return;
  }
  const VehicleState& state = r.dsrv_state();
  if (state.fault != StateFault::kNone) {
    Fail("vehicle state fault: %s", StateFaultName(state.fault));
    return;
  }

  switch (phase_) {
    case MissionPhase::kSeal:
      if (mm.phase() == MatingPhase::kSeated && !dewater_requested_) {
        dewater_requested_ = true;
        Log("seated on the %s's seat: dewater the skirt", where);
        r.Command(dewater_);
      } else if (mm.phase() == MatingPhase::kSealed) {
        if (trip_ == 0) {
          // The mated start: nobody to move; the mother gets under way for the release.
          start_seal_time_ = now;
          imbalance_at_start_ = Imbalance();
          r.CommandMother(settings_.mother_speed, 0);
          BeginTrip();
          Enter(MissionPhase::kCloseHatches,
                "trip 1: mated and sealed; the mother under way at %.2f m/s; hatches shut for the "
                "release",
                settings_.mother_speed);
        } else {
          MissionTrip& t = trips_[size_t(trip_ - 1)];
          (mother ? t.landing_speed_mother : t.landing_speed_rescue) = mm.landing_speed();
          (mother ? t.landing_impulse_mother : t.landing_impulse_rescue) = mm.landing_impulse();
          Enter(MissionPhase::kDrainTrunk,
                "sealed: the %s drains the upper hatch cavity and the trunk to one atmosphere",
                where);
        }
      } else if (trip_ == 0 && now > settings_.start_seal_within) {
        Fail("not sealed on the mother %.0f s after the start (mating %s)", now,
             MatingPhaseName(mm.phase()).data());
      }
      break;
    case MissionPhase::kDrainTrunk:
      if (in_phase >= settings_.drain_trunk_time) {
        Enter(MissionPhase::kOpenHatches,
              "trunk drained after %.0f s: open the upper, then lower "
              "hatch",
              in_phase);
      }
      break;
    case MissionPhase::kOpenHatches:
      if (in_phase >= settings_.open_hatches_time) {
        r.Command(transfer_);
        if (mother) {
          Enter(MissionPhase::kTransfer, "hatches open: offload %d rescuees to the mother",
                mm.rescuees_aboard());
        } else {
          Enter(MissionPhase::kTransfer,
                "hatches open: take %d aboard, passing variable ballast to the submarine",
                to_pick_up_);
        }
      }
      break;
    case MissionPhase::kTransfer: {
      if (mm.phase() != MatingPhase::kTransfer) break;
      const bool complete =
          mother ? mm.rescuees_aboard() == 0 : mm.rescuees_aboard() >= to_pick_up_;
      if (!complete) break;
      // The last person's mass acts from the substep after the count: weigh a second later.
      if (complete_since_ < 0) complete_since_ = now;
      if (now - complete_since_ < 1.0) break;
      MissionTrip& t = trips_[size_t(trip_ - 1)];
      const double imbalance = Imbalance();
      if (mother) {
        t.rescued = to_pick_up_;
        rescued_ += to_pick_up_;
        t.imbalance_after_offload = imbalance;
        EndTrip();
        Log("offload complete: %d on the mother, of %d; mass %.1f kg, displacement %.1f kg: "
            "(W-B)/B %+.5f",
            rescued_, settings_.crew, state.mass, r.water().density() * state.submerged_volume,
            imbalance);
        if (rescued_ >= settings_.crew) {
          Enter(MissionPhase::kDone, "the crew is out: %d rescued in %d trips", rescued_, trip_);
          return;
        }
        BeginTrip();
        Enter(MissionPhase::kCloseHatches,
              "trip %d: %d still aboard the disabled submarine; "
              "shut the hatches",
              trip_, settings_.crew - rescued_);
      } else {
        t.imbalance_after_pickup = imbalance;
        t.ballast_passed = mm.ballast_passed();
        Log("transfer complete: %d aboard (%.0f kg), %.0f kg of ballast passed; mass %.1f kg, "
            "displacement %.1f kg: (W-B)/B %+.5f",
            mm.rescuees_aboard(), mm.transferred_mass(), mm.ballast_passed(), state.mass,
            r.water().density() * state.submerged_volume, imbalance);
        if (std::abs(imbalance) > settings_.neutral_tolerance) {
          Fail("trip %d: the DSRV is %+.2f %% off neutral after the transfer (limit %.2f %%)",
               trip_, 100 * imbalance, 100 * settings_.neutral_tolerance);
          return;
        }
        Enter(MissionPhase::kCloseHatches, "shut the lower, then upper hatch");
      }
      break;
    }
    case MissionPhase::kCloseHatches:
      if (in_phase >= settings_.close_hatches_time) {
        r.Command(flood_);
        Enter(MissionPhase::kFloodSkirt, "hatches shut: flood the skirt");
      }
      break;
    case MissionPhase::kFloodSkirt:
      if (mm.phase() == MatingPhase::kReleased) {
        // A landing goal becomes the climb to the hover point once the seal is released.
        land_.seat = mother ? settings_.mother_seat : settings_.rescue_seat;
        r.Command(land_);
        r.Command(depart_);
        Enter(MissionPhase::kLiftOff, "skirt equalised, seal released: lift off the %s", where);
      }
      break;
    case MissionPhase::kLiftOff:
      if (mm.rim_height() >= kLiftedOff) {
        if (mother) {
          r.CommandMother(0, 0);
          r.SetTargetMother(false);
          StartMating(false);
          transit_depth_ = state.depth;  // out at the depth it leaves at; descend on approach
          Aim(transit_depth_, settings_.transit_speed);
          Enter(MissionPhase::kTransit,
                "clear of the mother (ordered to stop): transit at "
                "%.1f m/s to the disabled submarine",
                settings_.transit_speed);
        } else {
          r.SetTargetMother(true);
          StartMating(true);
          // Back at the shallower of the two depths: climb on the way.
          transit_depth_ = std::min(state.depth, AimPoint().z());
          Aim(transit_depth_, settings_.transit_speed);
          Enter(MissionPhase::kTransit,
                "clear of the disabled submarine with %d aboard: transit "
                "at %.1f m/s to the mother",
                r.mating().rescuees_aboard(), settings_.transit_speed);
        }
        next_aim_ = now + settings_.heading_interval;
      }
      break;
    case MissionPhase::kTransit:
    case MissionPhase::kApproach: {
      const Vector3 aim = AimPoint();
      const double distance = (aim - state.position_ned).head<2>().norm();
      if (phase_ == MissionPhase::kTransit && distance < settings_.slow_distance) {
        Aim(aim.z(), settings_.approach_speed);
        Enter(MissionPhase::kApproach, "%.0f m from the aim point: slow to %.1f m/s, %s to %.0f m",
              distance, settings_.approach_speed, aim.z() > state.depth ? "descend" : "climb",
              aim.z());
        next_aim_ = now + settings_.heading_interval;
      } else if (phase_ == MissionPhase::kApproach && distance < settings_.approach_distance) {
        land_.seat = mother ? settings_.mother_seat : settings_.rescue_seat;
        r.Command(land_);
        if (mother) r.CommandMother(settings_.mother_speed, 0);
        Enter(MissionPhase::kLand,
              "%.0f m from the aim point: landing guidance to the %s's %s "
              "seat%s",
              distance, where, land_.seat.c_str(), mother ? ", the mother under way" : "");
      } else if (now >= next_aim_) {
        Aim(phase_ == MissionPhase::kTransit ? transit_depth_ : aim.z(),
            phase_ == MissionPhase::kTransit ? settings_.transit_speed : settings_.approach_speed);
        next_aim_ = now + settings_.heading_interval;
      }
      break;
    }
    case MissionPhase::kLand:
      if (mm.phase() != MatingPhase::kFree) {
        Enter(MissionPhase::kSeal, "rim on the %s's seat at %.3f m/s: seat, then dewater", where,
              mm.landing_speed());
      }
      break;
    case MissionPhase::kDone:
    case MissionPhase::kFailed:
      break;
  }
}

void MissionRunner::Step() {
  if (finished()) return;
  Decide();
  if (finished()) return;
  runner_->Step();
  peak_impulse_ = std::max(peak_impulse_, runner_->contact_impulse());
  if (runner_->finished() && phase_ != MissionPhase::kDone) {
    Fail("out of time after %.0f s in %s (trip %d, %d of %d rescued)", runner_->time(),
         MissionPhaseName(phase_).data(), trip_, rescued_, settings_.crew);
  }
}

bool MissionRunner::finished() const {
  return phase_ == MissionPhase::kDone || phase_ == MissionPhase::kFailed;
}

void MissionRunner::Advance(double time) {
  while (!finished() && runner_->time() < time - 0.5 * runner_->substep()) Step();
}

void MissionRunner::Run() {
  while (!finished()) Step();
}

std::string MissionRunner::Caption() const {
  char text[160];
  const int planned = int(trips_.size());
  const char* where = at_mother() ? "mother submarine" : "disabled submarine";
  const char* what = "";
  switch (phase_) {
    case MissionPhase::kTransit:
    case MissionPhase::kApproach:
      what = at_mother() ? "returning to the" : "transit to the";
      break;
    case MissionPhase::kLand:
      what = "landing on the";
      break;
    case MissionPhase::kLiftOff:
      what = "lifting off the";
      break;
    default:
      what = "on the";
      break;
  }
  std::snprintf(text, sizeof text, "Trip %d/%d: %s (%s %s), %d of %d rescued", std::max(trip_, 1),
                planned, MissionPhaseName(phase_).data(), what, where, rescued_, settings_.crew);
  return text;
}

MissionSummary MissionRunner::Summary() const {
  MissionSummary s;
  s.name = runner_->scenario().name;
  s.passed = phase_ == MissionPhase::kDone;
  s.failure = failure_.data();
  s.crew = settings_.crew;
  s.rescued = rescued_;
  s.trips_planned = int(trips_.size());
  s.time = runner_->time();
  s.start_seal_time = start_seal_time_;
  s.shaft_energy = runner_->shaft_energy();
  s.peak_contact_impulse = runner_->Summary().peak_contact_impulse;
  s.imbalance_at_start = imbalance_at_start_;
  if (const Battery* b = runner_->battery()) {
    s.has_battery = true;
    s.battery_capacity = b->capacity();
    s.battery_energy = b->drawn().total();
    s.state_of_charge = b->state_of_charge();
  }
  for (int i = 0; i < trip_ && i < int(trips_.size()); ++i) s.trips.push_back(trips_[size_t(i)]);
  s.events = events_;
  return s;
}

void WriteMissionSummary(const MissionSummary& s, std::ostream& out) {
  char line[320];
  out << "mission: " << s.name << "\n";
  std::snprintf(line, sizeof line,
                "outcome: %s; %d of %d rescued in %zu trips (%d planned), %.0f s "
                "(%.2f h)\n",
                s.passed ? "PASS" : "FAIL", s.rescued, s.crew, s.trips.size(), s.trips_planned,
                s.time, s.time / 3600);
  out << line;
  if (!s.failure.empty()) out << "failure: " << s.failure << "\n";
  std::snprintf(line, sizeof line,
                "sealed on the mother at the start at %.1f s; (W-B)/B before the release %+.5f\n",
                s.start_seal_time, s.imbalance_at_start);
  out << line;
  std::snprintf(line, sizeof line,
                "shaft energy %.1f MJ (%.2f kWh); peak contact impulse %.0f N s\n",
                s.shaft_energy * 1e-6, s.shaft_energy / 3.6e6, s.peak_contact_impulse);
  out << line;
  if (s.has_battery) {
    std::snprintf(line, sizeof line, "battery: %.1f of %.1f kWh drawn, %.0f %% charge left\n",
                  s.battery_energy / 3.6e6, s.battery_capacity / 3.6e6, 100 * s.state_of_charge);
    out << line;
  }
  out << "trip  rescued  start [s]  end [s]  time [s]  battery [kWh]  charge left  shaft [kWh]  "
         "peak impulse [N s]  ballast [kg]  (W-B)/B pickup  (W-B)/B offload\n";
  for (const MissionTrip& t : s.trips) {
    std::snprintf(line, sizeof line,
                  "%4d  %7d  %9.1f  %7.1f  %8.1f  %13.2f  %10.0f%%  %11.2f  %18.0f  %12.0f  "
                  "%+14.5f  %+15.5f\n",
                  t.number, t.rescued, t.start, t.end, t.end - t.start, t.battery_energy / 3.6e6,
                  100 * t.state_of_charge, t.shaft_energy / 3.6e6, t.peak_contact_impulse,
                  t.ballast_passed, t.imbalance_after_pickup, t.imbalance_after_offload);
    out << line;
  }
  for (const MissionTrip& t : s.trips) {
    std::snprintf(line, sizeof line,
                  "trip %d landings: disabled submarine %.3f m/s, %.0f N s; mother %.3f m/s, "
                  "%.0f N s\n",
                  t.number, t.landing_speed_rescue, t.landing_impulse_rescue,
                  t.landing_speed_mother, t.landing_impulse_mother);
    out << line;
  }
  for (const MissionTrip& t : s.trips) {
    out << "trip " << t.number << " phases:\n";
    for (const MissionLeg& l : t.legs) {
      std::snprintf(line, sizeof line, "  %-14s %-8s %9.1f s  %8.1f s\n",
                    MissionPhaseName(l.phase).data(), l.at_mother ? "mother" : "disabled", l.start,
                    l.duration);
      out << line;
    }
  }
  out << "log:\n";
  for (const MissionEvent& e : s.events) {
    std::snprintf(line, sizeof line, "  %9.1f  trip %d  %-14s %-8s %s\n", e.time, e.trip,
                  MissionPhaseName(e.phase).data(), e.at_mother ? "mother" : "disabled",
                  e.reason.data());
    out << line;
  }
}

}  // namespace avalon
