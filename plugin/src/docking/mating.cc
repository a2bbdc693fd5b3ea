#include "avalon/docking/mating.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// Samples around the rim for the mean gap: even, so the integral of (1 + cos φ) is exact.
constexpr int kRimSamples = 32;

}  // namespace

std::string_view MatingPhaseName(MatingPhase phase) {
  switch (phase) {
    case MatingPhase::kFree:
      return "FREE";
    case MatingPhase::kContact:
      return "CONTACT";
    case MatingPhase::kSeated:
      return "SEATED";
    case MatingPhase::kDewatering:
      return "DEWATERING";
    case MatingPhase::kSealed:
      return "SEALED";
    case MatingPhase::kTransfer:
      return "TRANSFER";
    case MatingPhase::kFlooding:
      return "FLOODING";
    case MatingPhase::kReleased:
      return "RELEASED";
  }
  return "?";
}

double RimOverhang(double rim_radius, double offset, double seat_radius) {
  if (!(seat_radius > 0)) return 0;
  const double R = std::abs(rim_radius), d = std::abs(offset), S = seat_radius;
  if (d * R <= 0) return R > S ? 1.0 : 0.0;
  const double c = (S * S - d * d - R * R) / (2 * d * R);
  return std::acos(std::clamp(c, -1.0, 1.0)) / M_PI;
}

double MeanRimGap(double rim_radius, double tilt, double compliance, double imposed,
                  double residual, double lift) {
  // Midpoint rule around the rim; the local gap is R sin(tilt) (1 + cos φ) plus the rim's lift
  // above its seated height, less the gasket.
  const double tilt_lift = rim_radius * std::sin(std::abs(tilt));
  const double rise = std::max(0.0, lift);
  double sum = 0;
  for (int i = 0; i < kRimSamples; ++i) {
    const double phi = 2.0 * M_PI * (i + 0.5) / kRimSamples;
    sum += std::max(0.0, tilt_lift * (1.0 + std::cos(phi)) + rise - compliance);
  }
  return sum / kRimSamples + imposed + residual;
}

double OrificeFlow(double discharge_coefficient, double area, double pressure_difference,
                   double density) {
  if (pressure_difference <= 0) return 0;
  return discharge_coefficient * area * std::sqrt(2.0 * pressure_difference / density);
}

std::optional<SettingProblem> CheckMatingSettings(const MatingSettings& settings) {
  // Each limit as "<field> <what it must be>"; the first one broken is the problem.
  std::optional<SettingProblem> problem;
  auto Require = [&problem](bool ok, std::string_view what) {
    if (ok || problem) return;
    const size_t space = what.find(' ');
    problem =
        SettingProblem{std::string(what.substr(0, space)), std::string(what.substr(space + 1))};
  };
  const SkirtSettings& s = settings.skirt;
  Require(s.rim_radius > 0, "skirt.rim_radius must be > 0");
  Require(s.volume > 0, "skirt.volume must be > 0");
  Require(s.pump_rate > 0, "skirt.pump_rate must be > 0");
  Require(s.pump_time_constant > 0, "skirt.pump_time_constant must be > 0");
  Require(s.discharge_coefficient > 0 && s.discharge_coefficient <= 1,
          "skirt.discharge_coefficient must be in (0, 1]");
  Require(s.gasket_compliance >= 0, "skirt.gasket_compliance must be >= 0");
  Require(s.residual_gap >= 0, "skirt.residual_gap must be >= 0");
  Require(s.flood_valve_area > 0, "skirt.flood_valve_area must be > 0");
  Require(settings.tilt_tolerance > 0, "tilt_tolerance must be > 0");
  Require(settings.offset_tolerance > 0, "offset_tolerance must be > 0");
  Require(settings.seat_hold_time >= 0, "seat_hold_time must be >= 0");
  Require(settings.contact_loss_time >= 0, "contact_loss_time must be >= 0");
  Require(settings.hard_landing_speed > 0, "hard_landing_speed must be > 0");
  Require(settings.seat_timeout > 0, "seat_timeout must be > 0");
  Require(settings.dewater_stall_time > 0, "dewater_stall_time must be > 0");
  Require(settings.imposed_gap >= 0, "imposed_gap must be >= 0");
  Require(settings.seal_loss_fraction > 0 && settings.seal_loss_fraction <= 1,
          "seal_loss_fraction must be in (0, 1]");
  Require(settings.hatch_time >= 0, "hatch_time must be >= 0");
  Require(settings.rescuees >= 0 && settings.rescuees <= 1000, "rescuees must be in [0, 1000]");
  Require(settings.rescuee_mass >= 0, "rescuee_mass must be >= 0");
  Require(settings.transfer_interval > 0, "transfer_interval must be > 0");
  Require(settings.clear_height > 0, "clear_height must be > 0");
  Require(settings.ballast_limit >= 0, "ballast_limit must be >= 0");
  return problem;
}

MatingMonitor::MatingMonitor(const MatingSettings& settings)
    : MatingMonitor(settings, std::vector<MatingEvent>()) {}

MatingMonitor::MatingMonitor(const MatingSettings& settings, std::vector<MatingEvent>&& log)
    : settings_(settings), events_(std::move(log)) {
  if (const std::optional<SettingProblem> problem = CheckMatingSettings(settings))
    throw std::invalid_argument("MatingSettings: " + problem->field + " " + problem->message);
  const SkirtSettings& s = settings.skirt;
  skirt_area_ = M_PI * s.rim_radius * s.rim_radius;
  seal_.water_volume = s.volume;
  phase_time_.fill(-1.0);
  phase_time_[int(MatingPhase::kFree)] = 0;
  events_.clear();
  if (events_.capacity() < size_t(kMaxEvents)) events_.reserve(kMaxEvents);
}

void MatingMonitor::Restart(const MatingSettings& settings, int rescuees_aboard) {
  if (rescuees_aboard < 0)
    throw std::invalid_argument("MatingMonitor::Restart: rescuees aboard must be >= 0");
  // The log's storage is kept, so that a restart between substeps does not allocate.
  std::vector<MatingEvent> log = std::move(events_);
  *this = MatingMonitor(settings, std::move(log));
  rescuees_aboard_ = rescuees_aboard;
}

double MatingMonitor::ballast_passed() const {
  return std::min(transferred_mass(), settings_.ballast_limit);
}

double MatingMonitor::HoldDownForce() const {
  // The dry skirt's air displaces water: its buoyancy ρgV_dry pulls the DSRV off the seat.
  return std::max(0.0, PressureForce() - density_ * gravity_ * dry_volume());
}

double MatingMonitor::lift() const {
  return has_seated_height_ ? std::max(0.0, height_ - seated_height_) : 0.0;
}

bool MatingMonitor::SealLostForWantOfContact(double time, bool contact) {
  if (contact) {
    contact_lost_since_ = -1;
    return false;
  }
  if (contact_lost_since_ < 0) contact_lost_since_ = time;
  if (time - contact_lost_since_ < settings_.contact_loss_time) return false;
  // The skirt is open to the sea: water fills it at once and ΔP is gone.
  const double off = time - contact_lost_since_;
  seal_.pressure_difference = 0;
  seal_.water_volume = settings_.skirt.volume;
  seal_.leak_rate = seal_.pump_rate = seal_.flood_rate = 0;
  Fail(time, MatingPhase::kFree,
       "seal lost: rim off the seat for %.2f s (%.1f mm above its seated height), skirt open to "
       "the sea",
       off, lift() * 1e3);
  contact_lost_since_ = -1;
  aligned_since_ = -1;
  has_seated_height_ = false;
  return true;
}

void MatingMonitor::Log(double time, MatingPhase to, const char* format, va_list args) {
  if (int(events_.size()) >= kMaxEvents) {
    ++dropped_events_;
    return;
  }
  MatingEvent event;
  event.time = time;
  event.from = phase_;
  event.to = to;
  std::vsnprintf(event.reason.data(), event.reason.size(), format, args);
  events_.push_back(event);  // within the reserved capacity: no allocation
}

void MatingMonitor::Enter(double time, MatingPhase to, const char* format, ...) {
  va_list args;
  va_start(args, format);
  Log(time, to, format, args);
  va_end(args);
  phase_ = to;
  phase_entered_ = time;
  if (phase_time_[int(to)] < 0) phase_time_[int(to)] = time;
}

void MatingMonitor::Note(double time, const char* format, ...) {
  va_list args;
  va_start(args, format);
  Log(time, phase_, format, args);
  va_end(args);
}

void MatingMonitor::Fail(double time, MatingPhase to, const char* format, ...) {
  va_list args;
  va_start(args, format);
  if (!failed_) {
    va_list copy;
    va_copy(copy, args);
    std::vsnprintf(failure_.data(), failure_.size(), format, copy);
    va_end(copy);
  }
  failed_ = true;
  Log(time, to, format, args);
  va_end(args);
  phase_ = to;
  phase_entered_ = time;
  if (phase_time_[int(to)] < 0) phase_time_[int(to)] = time;
}

bool MatingMonitor::Aligned() const {
  return tilt_ <= settings_.tilt_tolerance && offset_ <= settings_.offset_tolerance;
}

double MatingMonitor::Gap() const {
  const SkirtSettings& s = settings_.skirt;
  return MeanRimGap(s.rim_radius, tilt_, s.gasket_compliance, settings_.imposed_gap, s.residual_gap,
                    lift());
}

bool MatingMonitor::RequestDewater(double time) {
  if (phase_ == MatingPhase::kSeated) {
    dewater_requested_ = true;
    return true;
  }
  Note(time, "dewater refused in %s: the skirt must be SEATED (tilt %.1f deg, offset %.3f m)",
       MatingPhaseName(phase_).data(), tilt_ * kRadToDeg, offset_);
  return false;
}

bool MatingMonitor::RequestTransfer(double time) {
  if (phase_ == MatingPhase::kSealed) {
    transfer_requested_ = true;
    return true;
  }
  Note(time, "transfer refused in %s: hatches open only when SEALED",
       MatingPhaseName(phase_).data());
  return false;
}

bool MatingMonitor::RequestFlood(double time) {
  if (phase_ == MatingPhase::kDewatering || phase_ == MatingPhase::kSealed ||
      phase_ == MatingPhase::kTransfer) {
    flood_requested_ = true;
    return true;
  }
  Note(time, "flood refused in %s: the skirt is not dewatered", MatingPhaseName(phase_).data());
  return false;
}

void MatingMonitor::StepSeal(double dt, const MatingGeometry& g) {
  const SkirtSettings& s = settings_.skirt;
  const double rho = g.water_density;
  const double sea = std::max(0.0, g.sea_pressure);
  const double gap = Gap();
  const double gap_area = 2.0 * M_PI * s.rim_radius * gap;
  seal_.mean_gap = gap;
  seal_.leak_rate = 0;
  seal_.pump_rate = 0;
  seal_.flood_rate = 0;
  const bool pumping = phase_ == MatingPhase::kDewatering || phase_ == MatingPhase::kSealed ||
                       phase_ == MatingPhase::kTransfer;
  if (pumping) {
    // The pump lowers the skirt's pressure until the leak matches it: the orifice law solved for
    // ΔP, ΔP_eq = ρ/2 (Q_pump / (C_d A_gap))², capped by the sea's pressure (the skirt then holds
    // air at one atmosphere and the pump starts to lower the water level).
    const double q_max = s.pump_rate;
    const double ca = s.discharge_coefficient * gap_area;
    const double dp_eq = ca > 0 ? 0.5 * rho * (q_max / ca) * (q_max / ca) : sea;
    const double dp_target = std::min(sea, dp_eq);
    // The pump draws the pressure down with a first-order lag (exact discretisation). A larger
    // gap lowers the balance: a skirt full of water (incompressible) follows it at once, while an
    // air pocket keeps the cabin's pressure until the leak has refilled it.
    if (dp_target >= seal_.pressure_difference) {
      const double a = 1.0 - std::exp(-dt / s.pump_time_constant);
      seal_.pressure_difference += a * (dp_target - seal_.pressure_difference);
    } else if (seal_.water_volume >= s.volume) {
      seal_.pressure_difference = dp_target;
    }
    seal_.leak_rate =
        OrificeFlow(s.discharge_coefficient, gap_area, seal_.pressure_difference, rho);
    seal_.pump_rate = seal_.water_volume > 0 || seal_.leak_rate > 0
                          ? std::min(q_max, seal_.leak_rate + seal_.water_volume / dt)
                          : 0.0;
    // The water level falls only once the skirt's pressure is at the cabin's (dp at the sea's).
    if (seal_.pressure_difference >= 0.999 * sea) {
      seal_.water_volume += (seal_.leak_rate - seal_.pump_rate) * dt;
    } else {
      seal_.pump_rate = std::min(q_max, seal_.leak_rate);
    }
    seal_.water_volume = std::clamp(seal_.water_volume, 0.0, s.volume);
  } else if (phase_ == MatingPhase::kFlooding) {
    // The flood valve and the leak let water back; ΔP stays until the air pocket is gone.
    seal_.flood_rate =
        OrificeFlow(s.discharge_coefficient, s.flood_valve_area, seal_.pressure_difference, rho);
    seal_.leak_rate =
        OrificeFlow(s.discharge_coefficient, gap_area, seal_.pressure_difference, rho);
    seal_.water_volume += (seal_.flood_rate + seal_.leak_rate) * dt;
    if (seal_.water_volume >= s.volume) {
      seal_.water_volume = s.volume;
      seal_.pressure_difference = 0;
    }
  } else {
    seal_.pressure_difference = 0;
    seal_.water_volume = s.volume;
  }
}

void MatingMonitor::Update(double time, double dt, const MatingGeometry& g) {
  // Geometry: tilt between the skirt axis and the inward seat normal, offset in the seat plane.
  const double cos_tilt = std::clamp(-g.rim_axis.dot(g.seat_normal), -1.0, 1.0);
  tilt_ = std::acos(cos_tilt);
  const Vector3 d = g.rim_center - g.seat_center;
  height_ = d.dot(g.seat_normal);
  offset_ = (d - height_ * g.seat_normal).norm();
  seat_radius_ = g.seat_radius;
  const bool contact = g.contact_points > 0;
  in_contact_ = contact;
  density_ = g.water_density;
  gravity_ = g.gravity;
  if (has_seated_height_) seated_height_ = std::min(seated_height_, height_);
  peak_impulse_ = std::max(peak_impulse_, g.contact_impulse);
  if (landed_ && time - landing_time_ <= 1.0) {
    landing_impulse_ = std::max(landing_impulse_, g.contact_impulse);
  }

  switch (phase_) {
    case MatingPhase::kFree:
      if (contact) {
        if (!landed_) {
          landed_ = true;
          landing_time_ = time;
          landing_speed_ = approach_speed_;
          landing_impulse_ = g.contact_impulse;
          hard_landing_ = approach_speed_ > settings_.hard_landing_speed;
        }
        if (approach_speed_ > settings_.hard_landing_speed) {
          Enter(time, MatingPhase::kContact,
                "HARD LANDING: rim met the seat at %.3f m/s (limit %.2f m/s), impulse %.1f N*s",
                approach_speed_, settings_.hard_landing_speed, g.contact_impulse);
        } else {
          Enter(time, MatingPhase::kContact, "rim met the seat at %.3f m/s, %d contact points",
                approach_speed_, g.contact_points);
        }
        aligned_since_ = -1;
        contact_lost_since_ = -1;
        seat_timeout_reported_ = false;
      }
      break;
    case MatingPhase::kContact:
    case MatingPhase::kSeated: {
      if (!contact) {
        if (contact_lost_since_ < 0) contact_lost_since_ = time;
        if (time - contact_lost_since_ >= settings_.contact_loss_time) {
          Enter(time, MatingPhase::kFree, "rim off the seat for %.2f s (rim %.3f m above it)",
                time - contact_lost_since_, height_);
          aligned_since_ = -1;
          has_seated_height_ = false;
          break;
        }
      } else {
        contact_lost_since_ = -1;
      }
      if (Aligned()) {
        if (aligned_since_ < 0) aligned_since_ = time;
      } else {
        aligned_since_ = -1;
      }
      if (phase_ == MatingPhase::kContact) {
        if (aligned_since_ >= 0 && time - aligned_since_ >= settings_.seat_hold_time) {
          Enter(time, MatingPhase::kSeated,
                "aligned for %.1f s: tilt %.2f deg <= %.2f, offset %.3f m <= %.3f",
                time - aligned_since_, tilt_ * kRadToDeg, settings_.tilt_tolerance * kRadToDeg,
                offset_, settings_.offset_tolerance);
          // The gap grows with the rim's lift above the lowest height it sits at from here on.
          seated_height_ = height_;
          has_seated_height_ = true;
        } else if (!seat_timeout_reported_ && time - phase_entered_ >= settings_.seat_timeout) {
          // Why the skirt cannot be dewatered from here: the part of the rim beyond the seat's
          // edge, open to the sea; else the gap this seating would leave.
          seat_timeout_reported_ = true;
          failed_ = true;
          const double overhang = RimOverhang(settings_.skirt.rim_radius, offset_, seat_radius_);
          const int n = std::snprintf(failure_.data(), failure_.size(),
                                      "cannot dewater: not seated after %.0f s, tilt %.1f deg "
                                      "(limit %.1f), offset %.3f m (limit %.3f); ",
                                      time - phase_entered_, tilt_ * kRadToDeg,
                                      settings_.tilt_tolerance * kRadToDeg, offset_,
                                      settings_.offset_tolerance);
          const size_t used = std::min<size_t>(std::max(0, n), failure_.size() - 1);
          char* rest = failure_.data() + used;
          const size_t room = failure_.size() - used;
          if (overhang > 0) {
            std::snprintf(rest, room,
                          "%.0f %% of the rim lies beyond the seat face's %.3f m edge, open to "
                          "the sea",
                          100 * overhang, seat_radius_);
          } else {
            const double gap = Gap();
            const double area = 2.0 * M_PI * settings_.skirt.rim_radius * gap;
            const double q = OrificeFlow(settings_.skirt.discharge_coefficient, area,
                                         std::max(0.0, g.sea_pressure), g.water_density);
            std::snprintf(rest, room,
                          "a %.0f mm rim gap would leak %.3g m^3/s against a %.3g "
                          "m^3/s pump",
                          gap * 1e3, q, settings_.skirt.pump_rate);
          }
          Note(time, "%s", failure_.data());
        }
      } else {
        if (aligned_since_ < 0) {
          Enter(time, MatingPhase::kContact, "alignment lost: tilt %.2f deg, offset %.3f m",
                tilt_ * kRadToDeg, offset_);
          has_seated_height_ = false;
        } else if (settings_.automatic || dewater_requested_) {
          dewater_requested_ = false;
          stall_since_ = -1;
          contact_lost_since_ = -1;
          Enter(time, MatingPhase::kDewatering, "pump started: mean rim gap %.2f mm, sea %.3g Pa",
                Gap() * 1e3, g.sea_pressure);
        }
      }
      break;
    }
    case MatingPhase::kDewatering: {
      if (SealLostForWantOfContact(time, contact)) break;
      StepSeal(dt, g);
      const double sea = std::max(0.0, g.sea_pressure);
      if (flood_requested_) {
        flood_requested_ = false;
        Enter(time, MatingPhase::kFlooding, "dewatering aborted by command");
      } else if (seal_.water_volume <= 0) {
        Enter(time, MatingPhase::kSealed,
              "skirt dry after %.1f s: dP %.3g Pa holds %.3g N, leak %.3g m^3/s",
              time - phase_entered_, seal_.pressure_difference, HoldDownForce(), seal_.leak_rate);
      } else if (seal_.pressure_difference < 0.99 * sea) {
        if (stall_since_ < 0) stall_since_ = time;
        if (time - stall_since_ >= settings_.dewater_stall_time) {
          Fail(time, MatingPhase::kFlooding,
               "cannot dewater: the %.1f mm rim gap (tilt %.1f deg, imposed %.1f mm) leaks the "
               "pump's %.3g m^3/s at dP %.3g Pa; %.3g Pa needed",
               seal_.mean_gap * 1e3, tilt_ * kRadToDeg, settings_.imposed_gap * 1e3,
               settings_.skirt.pump_rate, seal_.pressure_difference, sea);
        }
      } else {
        stall_since_ = -1;
      }
      break;
    }
    case MatingPhase::kSealed:
    case MatingPhase::kTransfer: {
      if (SealLostForWantOfContact(time, contact)) break;
      StepSeal(dt, g);
      if (flood_requested_) {
        flood_requested_ = false;
        Enter(time, MatingPhase::kFlooding, "flooding by command: %d rescuees aboard",
              rescuees_aboard_);
      } else if (seal_.water_volume >= settings_.seal_loss_fraction * settings_.skirt.volume) {
        Fail(time, MatingPhase::kFlooding,
             "seal lost: skirt refilled to %.0f%% (gap %.1f mm, leak %.3g m^3/s)",
             100.0 * seal_.water_volume / settings_.skirt.volume, seal_.mean_gap * 1e3,
             seal_.leak_rate);
      } else if (phase_ == MatingPhase::kSealed) {
        if (transfer_requested_ ||
            (settings_.automatic && time - phase_entered_ >= settings_.hatch_time)) {
          transfer_requested_ = false;
          next_transfer_ = time + settings_.transfer_interval;
          Enter(time, MatingPhase::kTransfer, "hatches open, trunk at one atmosphere");
        }
      } else {
        if (settings_.offload) {
          // Out to the mother submarine, and the ballast water back in with each of them.
          if (rescuees_aboard_ > 0 && time >= next_transfer_) {
            --rescuees_aboard_;
            next_transfer_ += settings_.transfer_interval;
          }
          if (rescuees_aboard_ == 0 && settings_.automatic) {
            Enter(time, MatingPhase::kFlooding, "offload complete: no rescuees aboard");
          }
        } else if (rescuees_aboard_ < settings_.rescuees && time >= next_transfer_) {
          ++rescuees_aboard_;
          next_transfer_ += settings_.transfer_interval;
        }
        if (!settings_.offload && rescuees_aboard_ >= settings_.rescuees && settings_.automatic) {
          Enter(time, MatingPhase::kFlooding,
                "transfer complete: %d rescuees (%.0f kg) aboard, %.0f kg of ballast passed over",
                rescuees_aboard_, transferred_mass(), ballast_passed());
        }
      }
      break;
    }
    case MatingPhase::kFlooding:
      if (SealLostForWantOfContact(time, contact)) break;
      StepSeal(dt, g);
      if (seal_.pressure_difference <= 0) {
        Enter(time, MatingPhase::kReleased, "skirt equalised after %.1f s: hold-down released",
              time - phase_entered_);
      }
      break;
    case MatingPhase::kReleased:
      StepSeal(dt, g);
      if (!lifted_clear_ && !contact && height_ >= settings_.clear_height) {
        lifted_clear_ = true;
        Note(time, "lifted clear: rim %.2f m above the seat", height_);
      }
      break;
  }

  // Approach speed along the seat normal, kept from substeps without contact for the landing.
  if (!contact) approach_speed_ = std::max(0.0, -g.rim_velocity.dot(g.seat_normal));
}

SkirtHoldDown::SkirtHoldDown(const MatingMonitor& monitor, const Vector3& rim_center_S,
                             const Vector3& rim_axis_S, const Vector3& cabin_S,
                             const Vector3& ballast_S)
    : monitor_(monitor),
      rim_center_S_(rim_center_S),
      rim_axis_S_(rim_axis_S.normalized()),
      cabin_S_(cabin_S),
      ballast_S_(ballast_S) {
  if (!rim_center_S.allFinite() || !(rim_axis_S.norm() > 0) || !cabin_S.allFinite() ||
      !ballast_S.allFinite()) {
    throw std::invalid_argument("SkirtHoldDown: rim, cabin and ballast positions must be finite");
  }
}

void SkirtHoldDown::Step(const EffectorContext& ctx, EffectorOutput* out) {
  // ΔP·A pushes the DSRV along the rim axis, onto the seat, and the seat the other way: it goes
  // through the contact, and only while there is one to return it.
  const double force = monitor_.PressureForce();
  const bool sealed_on_seat = monitor_.in_contact();
  if (force > 0 && sealed_on_seat) {
    out->contact_wrench.AddForceAt(force * rim_axis_S_, rim_center_S_);
  }
  // The dry skirt's air displaces water: buoyancy −ρ V_dry g at the skirt's centroid, half its
  // depth V/A inside the rim. On the seat it is part of the same pressure field: the water's
  // pressure on the dry cavity's top, (ΔP_rim − ρgh)·A with V = hA, is ΔP·A − ρgV_dry, and the
  // seat closes the cavity. It then goes through the contact with ΔP·A, so that the contact
  // returns the net seal force in full (a force the contact balances, given to the action's own
  // velocity, leaves a velocity of dt·F·(1/M_bt − 1/M) that the body never has: 1.5 mm/s for the
  // 12 kN of a dry 1.2 m³ skirt; docs/integration.md). Off the seat it is an ordinary force.
  const double dry = monitor_.dry_volume();
  if (dry > 0) {
    const Vector3 g_S = ctx.state.R_WS.transpose() * ctx.water.gravity_W();
    const double depth = monitor_.settings().skirt.volume / monitor_.skirt_area();
    Wrench& target = sealed_on_seat ? out->contact_wrench : out->wrench;
    target.AddForceAt(-monitor_.water_density() * dry * g_S,
                      rim_center_S_ - 0.5 * depth * rim_axis_S_);
  }
  // Rescuees in, the same mass of variable ballast water out (docs/references.md §3.1).
  const double moved = monitor_.transferred_mass();
  if (moved > 0) {
    out->point_masses.push_back({moved, cabin_S_});
    const double ballast = monitor_.ballast_passed();
    if (ballast > 0) out->point_masses.push_back({-ballast, ballast_S_});
  }
}

}  // namespace avalon
