#include "avalon/hydrodynamics_fleet.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "avalon/frames.h"
#include "avalon/water.h"
#include "internal/compiled_model.h"
#include "internal/fleet_kernels.h"
#include "internal/substep.h"

namespace avalon {
namespace {

using internal::Pack4;
using internal::SubstepLanes;
constexpr int kLanes = internal::LaneInfo<Pack4>::kWidth;

void ReadKinematicsBaseline(const internal::SubstepConstants& c, SubstepLanes<Pack4>* l) {
  internal::ReadKinematics(c, l);
}
void StepBaseline(const internal::SubstepConstants& c, SubstepLanes<Pack4>* l) {
  internal::RelativeVelocity(l);
  internal::Step(c, l);
}

internal::FleetKernels ChooseKernels(HydrodynamicsFleet::InstructionSet set) {
#if defined(AVALON_FLEET_AVX)
  if (set == HydrodynamicsFleet::InstructionSet::kBest && __builtin_cpu_supports("avx")) {
    return {internal::ReadKinematicsAvx, internal::StepAvx, "AVX"};
  }
#else
  (void)set;
#endif
  return {ReadKinematicsBaseline, StepBaseline, "baseline"};
}

}  // namespace

struct HydrodynamicsFleet::Impl {
  Impl(const VehicleModel& model, const Water& water, InstructionSet set)
      : compiled(model, water.density()), kernels(ChooseKernels(set)) {
    compiled.FillConstants(water, 0.0, &constants);
  }

  struct Vehicle {
    btRigidBody* body = nullptr;
    int saved_flags = 0;
    internal::VelocityShadow shadow;
    double controls[kControlSlots] = {};
    double wrench[6] = {};
    // The last substep's velocity through the water and current (S); the body's before it.
    Vector6 nu_r = Vector6::Zero();
    Vector3 current_S = Vector3::Zero();
  };

  Vehicle& at(int i) {
    if (i < 0 || i >= int(vehicles.size())) {
      throw std::out_of_range("HydrodynamicsFleet: no vehicle " + std::to_string(i));
    }
    return vehicles[size_t(i)];
  }

  // Reads vehicle v's body (pose, velocity through the shadow) into a one-lane reading, with the
  // current at its depth: what the action's ReadState does.
  void Read(const Vehicle& v, const Water& water, SubstepLanes<double>* l) const {
    internal::ReadBody(*v.body, v.shadow, l->R_WB, l->p_WB, l->v_W, l->w_W);
    internal::ReadKinematics(constants, l);
    const Vector3 current_W = water.ned().R_WN() * water.CurrentNed(l->position_ned[2]);
    for (int i = 0; i < 3; ++i) l->current_W[i] = current_W[i];
    internal::RelativeVelocity(l);
  }

  internal::CompiledModel compiled;
  internal::SubstepConstants constants;
  internal::FleetKernels kernels;
  std::vector<Vehicle> vehicles;
};

HydrodynamicsFleet::HydrodynamicsFleet(const VehicleModel& model, const Water& water,
                                       InstructionSet instruction_set)
    : water_(water), impl_(std::make_unique<Impl>(model, water, instruction_set)) {}

HydrodynamicsFleet::~HydrodynamicsFleet() {
  for (const Impl::Vehicle& v : impl_->vehicles) {
    internal::ReleaseBody(v.body, v.saved_flags, water_);
  }
}

int HydrodynamicsFleet::Add(btRigidBody* body) {
  for (const Impl::Vehicle& v : impl_->vehicles) {
    if (v.body == body && body != nullptr) {
      throw std::invalid_argument("HydrodynamicsFleet::Add: the body is already in the fleet");
    }
  }
  Impl::Vehicle v;
  v.saved_flags = internal::TakeOverBody(body, impl_->compiled.bullet_mass(),
                                         impl_->compiled.bullet_inertia_B(), "HydrodynamicsFleet");
  v.body = body;
  // Before the first substep, the state is the body as it was given (the action's RefreshState).
  SubstepLanes<double> l{};
  impl_->Read(v, water_, &l);
  v.nu_r = Eigen::Map<const Vector6>(l.nu_r);
  v.current_S = Vector3(l.current_S[0], l.current_S[1], l.current_S[2]);
  impl_->vehicles.push_back(v);
  return int(impl_->vehicles.size()) - 1;
}

void HydrodynamicsFleet::Remove(int vehicle) {
  Impl::Vehicle& v = impl_->at(vehicle);
  internal::ReleaseBody(v.body, v.saved_flags, water_);
  v = impl_->vehicles.back();
  impl_->vehicles.pop_back();
}

int HydrodynamicsFleet::size() const { return int(impl_->vehicles.size()); }
btRigidBody* HydrodynamicsFleet::body(int vehicle) const { return impl_->at(vehicle).body; }
const VehicleModel& HydrodynamicsFleet::model() const { return impl_->compiled.model(); }
const char* HydrodynamicsFleet::instruction_set() const { return impl_->kernels.instruction_set; }

void HydrodynamicsFleet::SetControl(int vehicle, ControlSlot slot, double value) {
  Impl::Vehicle& v = impl_->at(vehicle);
  if (slot >= kControlSlots) throw std::invalid_argument("SetControl: no such control slot");
  if (!std::isfinite(value)) throw std::invalid_argument("SetControl: value must be finite");
  v.controls[slot] = value;
}

double HydrodynamicsFleet::control(int vehicle, ControlSlot slot) const {
  if (slot >= kControlSlots) throw std::invalid_argument("control: no such control slot");
  return impl_->at(vehicle).controls[slot];
}

void HydrodynamicsFleet::SetWrench(int vehicle, const Wrench& wrench_S) {
  Impl::Vehicle& v = impl_->at(vehicle);
  if (!wrench_S.force.allFinite() || !wrench_S.moment.allFinite()) {
    throw std::invalid_argument("SetWrench: the wrench must be finite");
  }
  for (int i = 0; i < 3; ++i) {
    v.wrench[i] = wrench_S.force[i];
    v.wrench[3 + i] = wrench_S.moment[i];
  }
}

Wrench HydrodynamicsFleet::wrench(int vehicle) const {
  const Impl::Vehicle& v = impl_->at(vehicle);
  return {Vector3(v.wrench[0], v.wrench[1], v.wrench[2]),
          Vector3(v.wrench[3], v.wrench[4], v.wrench[5])};
}

VehicleState HydrodynamicsFleet::state(int vehicle) const {
  const Impl::Vehicle& v = impl_->at(vehicle);
  SubstepLanes<double> l{};
  impl_->Read(v, water_, &l);
  const VehicleModel& model = impl_->compiled.model();
  VehicleState s;
  s.time = water_.time();
  s.R_WS = Eigen::Map<const Matrix3>(l.R_WS);
  s.R_NS = water_.ned().R_WN().transpose() * s.R_WS;
  s.p_WoO_W = Vector3(l.p_WoO_W[0], l.p_WoO_W[1], l.p_WoO_W[2]);
  s.position_ned = Vector3(l.position_ned[0], l.position_ned[1], l.position_ned[2]);
  s.depth = s.position_ned.z();
  s.current_S = v.current_S;
  s.nu_r = v.nu_r;
  s.nu = v.nu_r;
  s.nu.head<3>() += v.current_S;
  s.mass = model.mass.mass;
  s.center_of_gravity = model.mass.center_of_gravity;
  s.submerged_volume = model.hydrostatics.displaced_volume;
  s.center_of_buoyancy = model.hydrostatics.center_of_buoyancy;
  s.wetted_fraction = 1;
  return s;
}

double HydrodynamicsFleet::KineticEnergy(int vehicle) const {
  const Impl::Vehicle& v = impl_->at(vehicle);
  const Matrix6& M_A = impl_->compiled.added_mass_O();
  const Matrix6 M_RB = Eigen::Map<const Matrix6>(impl_->constants.M) - M_A;
  Vector6 nu = v.nu_r;
  nu.head<3>() += v.current_S;
  return 0.5 * nu.dot(M_RB * nu) + 0.5 * v.nu_r.dot(M_A * v.nu_r);
}

void HydrodynamicsFleet::updateAction(btCollisionWorld*, btScalar bullet_dt) {
  const double dt = double(bullet_dt);
  if (!(dt > 0)) return;
  Impl& f = *impl_;
  internal::SubstepConstants& c = f.constants;
  f.compiled.SetDampingScale(dt, 1.0, &c);
  const Matrix3& R_WN = water_.ned().R_WN();
  const int count = int(f.vehicles.size());
  SubstepLanes<Pack4> l;
  for (int first = 0; first < count; first += kLanes) {
    // Gather four vehicles into the lanes; a last, partial group repeats its last vehicle.
    const int used = count - first < kLanes ? count - first : kLanes;
    for (int lane = 0; lane < kLanes; ++lane) {
      const Impl::Vehicle& v = f.vehicles[size_t(first + (lane < used ? lane : used - 1))];
      double R_WB[9], p_WB[3], v_W[3], w_W[3];
      internal::ReadBody(*v.body, v.shadow, R_WB, p_WB, v_W, w_W);
      for (int i = 0; i < 9; ++i) l.R_WB[i][lane] = R_WB[i];
      for (int i = 0; i < 3; ++i) {
        l.p_WB[i][lane] = p_WB[i];
        l.v_W[i][lane] = v_W[i];
        l.w_W[i][lane] = w_W[i];
      }
      for (int i = 0; i < kControlSlots; ++i) l.controls[i][lane] = v.controls[i];
      for (int i = 0; i < 6; ++i) l.tau[i][lane] = v.wrench[i];
    }
    f.kernels.read_kinematics(c, &l);
    // The current at each vehicle's depth.
    for (int lane = 0; lane < kLanes; ++lane) {
      const Vector3 current_W = R_WN * water_.CurrentNed(l.position_ned[2][lane]);
      for (int i = 0; i < 3; ++i) l.current_W[i][lane] = current_W[i];
    }
    f.kernels.step(c, &l);
    // Scatter: impulses to the bodies whose step was finite (as the action, leave the others).
    for (int lane = 0; lane < used; ++lane) {
      Impl::Vehicle& v = f.vehicles[size_t(first + lane)];
      for (int i = 0; i < 3; ++i) v.current_S[i] = l.current_S[i][lane];
      if (l.ok[lane] == 0) {
        for (int i = 0; i < 6; ++i) v.nu_r[i] = l.nu_r[i][lane];
        continue;
      }
      v.body->applyCentralImpulse(btVector3(btScalar(l.impulse_W[0][lane]),
                                            btScalar(l.impulse_W[1][lane]),
                                            btScalar(l.impulse_W[2][lane])));
      v.body->applyTorqueImpulse(btVector3(btScalar(l.angular_impulse_W[0][lane]),
                                           btScalar(l.angular_impulse_W[1][lane]),
                                           btScalar(l.angular_impulse_W[2][lane])));
      const double v_next[3] = {l.v_next_W[0][lane], l.v_next_W[1][lane], l.v_next_W[2][lane]};
      const double w_next[3] = {l.w_next_W[0][lane], l.w_next_W[1][lane], l.w_next_W[2][lane]};
      v.shadow.Remember(*v.body, v_next, w_next);
      for (int i = 0; i < 6; ++i) v.nu_r[i] = l.nu_r_next[i][lane];
    }
  }
}

}  // namespace avalon
