#include "scenario/telemetry.h"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

#include "avalon/actuators/trim.h"
#include "avalon/scenario/runner.h"
#include "avalon/water.h"

namespace avalon::internal {

void TelemetryWriter::Start(std::ostream* out, const ScenarioRunner& runner) {
  out_ = out;
  if (!out_) return;
  std::ostream& o = *out_;
  o << "time,phase,guidance,stage,north,east,down,roll,pitch,yaw,u,v,w,p,q,r,u_r,v_r,w_r,"
       "mass,sub_north,sub_east,sub_down,sub_yaw,sub_speed,rim_height,tilt,offset,"
       "rim_contacts,rim_impulse,skirt_water,skirt_dp,hold_down,leak,clearance,"
       "tau_x,tau_y,tau_z,tau_k,tau_m,tau_n";
  for (const std::string& name : runner.channel_names()) o << ",f_" << name;
  for (const TrimSystem* t : runner.trim().trims()) o << ",trim_" << t->name();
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
  put(s.attitude().roll);
  put(s.attitude().pitch);
  put(s.attitude().yaw);
  for (int i = 0; i < 6; ++i) put(s.nu(i));
  for (int i = 0; i < 3; ++i) put(s.nu_r(i));
  put(s.mass);
  for (int i = 0; i < 3; ++i) put(sub_ned(i));
  put(sub.attitude.yaw);
  put(sub.speed);
  put(mating.rim_height());
  put(mating.tilt());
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
  n += std::snprintf(buffer + n, sizeof buffer - n, "\n");
  out_->write(buffer, std::min<int>(n, int(sizeof buffer) - 1));
}

}  // namespace avalon::internal
