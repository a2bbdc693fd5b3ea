#include "scenario/telemetry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "avalon/actuators/trim.h"
#include "avalon/power/battery.h"
#include "avalon/scenario/runner.h"
#include "avalon/water.h"

namespace avalon::internal {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

void TelemetryWriter::Start(std::ostream* out, const ScenarioRunner& runner) {
  out_ = out;
  if (!out_) return;
  std::ostream& o = *out_;
  // Every column names its unit: SI, except the attitude angles in degrees (as people read them;
  // the rates stay rad/s). NED position from the mean free surface, so down is the depth. f_* and
  // trim_* are fractions, -1..1 of full thrust and 0..1 of the trim water forward.
  o << "time_s,phase,guidance,stage,north_m,east_m,depth_m,roll_deg,pitch_deg,yaw_deg,"
       "u_m_s,v_m_s,w_m_s,p_rad_s,q_rad_s,r_rad_s,u_r_m_s,v_r_m_s,w_r_m_s,"
       "mass_kg,sub_north_m,sub_east_m,sub_depth_m,sub_yaw_deg,sub_speed_m_s,rim_height_m,"
       "tilt_deg,offset_m,rim_contacts,rim_impulse_N_s,skirt_water_m3,skirt_dp_Pa,hold_down_N,"
       "leak_m3_s,clearance_m,tau_x_N,tau_y_N,tau_z_N,tau_k_N_m,tau_m_N_m,tau_n_N_m";
  for (const std::string& name : runner.channel_names()) o << ",f_" << name;
  for (const TrimSystem* t : runner.trim().trims()) o << ",trim_" << t->name();
  // With a [battery]: the energy left and the electric draw of the substep.
  if (runner.battery()) o << ",battery_Wh,battery_W";
  o << "\n";
  next_ = 0;
}

void TelemetryWriter::Sample(const ScenarioRunner& runner, const DockingContacts& contacts) {
  const double substep = runner.substep();
  if (out_ && runner.time() + 0.5 * substep >= next_) {
    WriteRow(runner, contacts);
    next_ += std::max(runner.scenario().telemetry_interval, substep);
  }
}

void TelemetryWriter::WriteRow(const ScenarioRunner& runner, const DockingContacts& contacts) {
  // %.17g: every double in full, so equal runs give byte-equal files. snprintf into a fixed
  // buffer keeps the row free of allocation.
  char buffer[4096];
  int n = 0;
  auto put = [&](double v) { n += std::snprintf(buffer + n, sizeof buffer - n, ",%.17g", v); };
  const VehicleState& s = runner.dsrv_state();
  const SubmarineMotion& sub = runner.submarine().motion();
  const NedFrame& ned = runner.water().ned();
  const MatingMonitor& mating = runner.mating();
  const AutopilotOutputs& controls = runner.controls();
  const Vector3 sub_ned = ned.PositionNed(runner.submarine_pose().p_W);
  n += std::snprintf(buffer, sizeof buffer, "%.17g,%s,%s,%d", runner.time(),
                     MatingPhaseName(mating.phase()).data(),
                     GuidanceModeName(runner.autopilot().mode()).data(),
                     runner.autopilot().landing_stage());
  for (int i = 0; i < 3; ++i) put(s.position_ned(i));
  put(s.attitude().roll * kRadToDeg);
  put(s.attitude().pitch * kRadToDeg);
  put(s.attitude().yaw * kRadToDeg);
  for (int i = 0; i < 6; ++i) put(s.nu(i));
  for (int i = 0; i < 3; ++i) put(s.nu_r(i));
  put(s.mass);
  for (int i = 0; i < 3; ++i) put(sub_ned(i));
  put(sub.attitude.yaw * kRadToDeg);
  put(sub.speed);
  put(mating.rim_height());
  put(mating.tilt() * kRadToDeg);
  put(mating.offset());
  put(contacts.rim_contacts);
  put(contacts.rim_impulse);
  put(mating.seal().water_volume);
  put(mating.seal().pressure_difference);
  put(mating.HoldDownForce());
  put(mating.seal().leak_rate);
  put(runner.clearance());
  for (int i = 0; i < 3; ++i) put(controls.desired.force(i));
  for (int i = 0; i < 3; ++i) put(controls.desired.moment(i));
  for (size_t i = 0; i < runner.channel_names().size() && n < 3800; ++i) put(controls.fractions[i]);
  for (const TrimSystem* t : runner.trim().trims()) {
    if (n < 3800) put(t->forward_fraction());
  }
  if (const Battery* battery = runner.battery(); battery && n < 3800) {
    put(battery->energy() / 3600.0);
    put(battery->power());
  }
  n += std::snprintf(buffer + n, sizeof buffer - n, "\n");
  out_->write(buffer, std::min<int>(n, int(sizeof buffer) - 1));
}

}  // namespace avalon::internal
