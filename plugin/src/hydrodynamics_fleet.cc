#include "avalon/hydrodynamics_fleet.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btIDebugDraw.h>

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

void ReadFleetGroupBaseline(const internal::SubstepConstants& c, const internal::FleetGroup& g,
                            const internal::Mask4& own, SubstepLanes<Pack4>* l) {
  internal::ReadFleetGroup(c, g, own, l);
}
void StepFleetGroupBaseline(const internal::SubstepConstants& c, SubstepLanes<Pack4>* l,
                            internal::FleetGroup* g) {
  internal::StepFleetGroup(c, l, g);
}

internal::FleetKernels ChooseKernels(HydrodynamicsFleet::InstructionSet set) {
#if defined(AVALON_FLEET_AVX)
  if (set == HydrodynamicsFleet::InstructionSet::kBest && __builtin_cpu_supports("avx")) {
    return {internal::ReadFleetGroupAvx, internal::StepFleetGroupAvx, "AVX"};
  }
#else
  (void)set;
#endif
  return {ReadFleetGroupBaseline, StepFleetGroupBaseline, "baseline"};
}

}  // namespace

struct HydrodynamicsFleet::Impl {
  Impl(const VehicleModel& model, const Water& water, InstructionSet set)
      : compiled(model, water.density()), kernels(ChooseKernels(set)) {
    compiled.FillConstants(water, 0.0, &scaled, &constants);
  }

  // A vehicle's velocity shadow (internal::VelocityShadow) is split: the Bullet-side part, read
  // and written per body, here; the doubles, read and written four at a time, in its group.
  struct Vehicle {
    btRigidBody* body = nullptr;
    int saved_flags = 0;
    btVector3 stored_v_W{0, 0, 0};  ///< what Bullet held after the last impulses
    btVector3 stored_w_W{0, 0, 0};
    bool shadow_valid = false;  ///< VelocityShadow::valid
    // The first fault (VehicleState::fault), as the action latches it.
    StateFault fault = StateFault::kNone;
    double fault_time = 0;
    double fault_value = 0;
  };
  using Group = internal::FleetGroup;  // fleet_kernels.h

  /// Vehicle i's velocity shadow, whole.
  internal::VelocityShadow Shadow(int i) const {
    const Vehicle& v = vehicles[size_t(i)];
    const Group& g = groups[size_t(i / kLanes)];
    const int k = lane(i);
    internal::VelocityShadow s;
    for (int j = 0; j < 3; ++j) {
      s.v_W[j] = g.shadow_v_W[j][k];
      s.w_W[j] = g.shadow_w_W[j][k];
      s.current_W[j] = g.shadow_current_W[j][k];
    }
    for (int j = 0; j < 6; ++j) s.nu_r[j] = g.shadow_nu_r[j][k];
    s.has_nu_r = v.shadow_valid;
    s.stored_v_W = v.stored_v_W;
    s.stored_w_W = v.stored_w_W;
    s.valid = v.shadow_valid;
    return s;
  }

  Vehicle& at(int i) {
    if (i < 0 || i >= int(vehicles.size())) {
      throw std::out_of_range("HydrodynamicsFleet: no vehicle " + std::to_string(i));
    }
    return vehicles[size_t(i)];
  }
  Group& group(int i) { return groups[size_t(i / kLanes)]; }
  static int lane(int i) { return i % kLanes; }

  internal::CompiledModel compiled;
  internal::ScaledCoefficients scaled;
  internal::SubstepConstants constants;
  internal::FleetKernels kernels;
  std::vector<Vehicle> vehicles;
  std::vector<Group> groups;
  std::uint64_t memory_revision = 0;  ///< the water's current_revision() at the last substep
};

HydrodynamicsFleet::HydrodynamicsFleet(const VehicleModel& model, const Water& water,
                                       InstructionSet instruction_set)
    : water_(water), impl_(std::make_unique<Impl>(model, water, instruction_set)) {}

// The bodies and the water may be gone by now (any teardown order is allowed): touch none.
HydrodynamicsFleet::~HydrodynamicsFleet() = default;

int HydrodynamicsFleet::Add(btRigidBody* body) {
  Impl& f = *impl_;
  for (const Impl::Vehicle& v : f.vehicles) {
    if (v.body == body && body != nullptr) {
      throw std::invalid_argument("HydrodynamicsFleet::Add: the body is already in the fleet");
    }
  }
  Impl::Vehicle v;
  v.saved_flags = internal::TakeOverBody(body, f.compiled.bullet_mass(),
                                         f.compiled.bullet_inertia_B(), "HydrodynamicsFleet");
  v.body = body;
  const int index = int(f.vehicles.size());
  if (index % kLanes == 0) f.groups.emplace_back();
  f.vehicles.push_back(v);
  // Before the first substep, the state is the body as it was given (the action's RefreshState).
  SubstepLanes<double> l{};
  internal::ReadVehicle(*v.body, internal::VelocityShadow{}, f.constants, water_, &l);
  Impl::Group& g = f.group(index);
  const int lane = Impl::lane(index);
  g.memory_valid[lane] = 0;
  for (int i = 0; i < kControlSlots; ++i) g.controls[i][lane] = 0;
  for (int i = 0; i < 6; ++i) {
    g.wrench[i][lane] = 0;
    g.nu_r[i][lane] = l.nu_r[i];
  }
  for (int i = 0; i < 3; ++i) g.current_S[i][lane] = l.current_S[i];
  return index;
}

btRigidBody* HydrodynamicsFleet::Remove(int vehicle) {
  Impl& f = *impl_;
  Impl::Vehicle& v = f.at(vehicle);
  btRigidBody* const body = v.body;
  internal::ReleaseBody(body, v.saved_flags, water_);
  // The last vehicle moves to the freed index, its lanes with it.
  const int last = int(f.vehicles.size()) - 1;
  v = f.vehicles.back();
  Impl::Group& to = f.group(vehicle);
  const Impl::Group& from = f.group(last);
  const int a = Impl::lane(vehicle), b = Impl::lane(last);
  for (int i = 0; i < kControlSlots; ++i) to.controls[i][a] = from.controls[i][b];
  for (int i = 0; i < 6; ++i) {
    to.wrench[i][a] = from.wrench[i][b];
    to.nu_r[i][a] = from.nu_r[i][b];
  }
  for (int i = 0; i < 3; ++i) {
    to.current_S[i][a] = from.current_S[i][b];
    to.shadow_v_W[i][a] = from.shadow_v_W[i][b];
    to.shadow_w_W[i][a] = from.shadow_w_W[i][b];
    to.shadow_current_W[i][a] = from.shadow_current_W[i][b];
    to.memory_current_W[i][a] = from.memory_current_W[i][b];
  }
  for (int i = 0; i < 6; ++i) to.shadow_nu_r[i][a] = from.shadow_nu_r[i][b];
  to.memory_depth[a] = from.memory_depth[b];
  to.memory_valid[a] = from.memory_valid[b];
  f.vehicles.pop_back();
  if (last % kLanes == 0) f.groups.pop_back();
  return body;
}

int HydrodynamicsFleet::size() const { return int(impl_->vehicles.size()); }
btRigidBody* HydrodynamicsFleet::body(int vehicle) const { return impl_->at(vehicle).body; }
const VehicleModel& HydrodynamicsFleet::model() const { return impl_->compiled.model(); }
const char* HydrodynamicsFleet::instruction_set() const { return impl_->kernels.instruction_set; }

void HydrodynamicsFleet::SetControl(int vehicle, ControlSlot slot, double value) {
  impl_->at(vehicle);
  if (slot >= kControlSlots) throw std::invalid_argument("SetControl: no such control slot");
  if (!std::isfinite(value)) throw std::invalid_argument("SetControl: value must be finite");
  impl_->group(vehicle).controls[slot][Impl::lane(vehicle)] = value;
}

double HydrodynamicsFleet::control(int vehicle, ControlSlot slot) const {
  impl_->at(vehicle);
  if (slot >= kControlSlots) throw std::invalid_argument("control: no such control slot");
  return impl_->group(vehicle).controls[slot][Impl::lane(vehicle)];
}

void HydrodynamicsFleet::SetWrench(int vehicle, const Wrench& wrench_S) {
  impl_->at(vehicle);
  if (!wrench_S.force.allFinite() || !wrench_S.moment.allFinite()) {
    throw std::invalid_argument("SetWrench: the wrench must be finite");
  }
  Impl::Group& g = impl_->group(vehicle);
  const int lane = Impl::lane(vehicle);
  for (int i = 0; i < 3; ++i) {
    g.wrench[i][lane] = wrench_S.force[i];
    g.wrench[3 + i][lane] = wrench_S.moment[i];
  }
}

Wrench HydrodynamicsFleet::wrench(int vehicle) const {
  impl_->at(vehicle);
  const Impl::Group& g = impl_->group(vehicle);
  const int lane = Impl::lane(vehicle);
  return {Vector3(g.wrench[0][lane], g.wrench[1][lane], g.wrench[2][lane]),
          Vector3(g.wrench[3][lane], g.wrench[4][lane], g.wrench[5][lane])};
}

VehicleState HydrodynamicsFleet::state(int vehicle) const {
  const Impl::Vehicle& v = impl_->at(vehicle);
  const Impl::Group& g = impl_->group(vehicle);
  const int lane = Impl::lane(vehicle);
  SubstepLanes<double> l{};
  internal::ReadVehicle(*v.body, impl_->Shadow(vehicle), impl_->constants, water_, &l);
  VehicleState s;
  internal::SetStateFromReading(l, water_, &s);
  // The velocity is the one the last substep ended with, as the action's state() has it.
  for (int i = 0; i < 6; ++i) s.nu_r[i] = g.nu_r[i][lane];
  for (int i = 0; i < 3; ++i) s.current_S[i] = g.current_S[i][lane];
  s.nu = s.nu_r;
  s.nu.head<3>() += s.current_S;
  const VehicleModel& model = impl_->compiled.model();
  s.mass = model.mass.mass;
  s.center_of_gravity = model.mass.center_of_gravity;
  s.submerged_volume = model.hydrostatics.displaced_volume;
  s.center_of_buoyancy = model.hydrostatics.center_of_buoyancy;
  s.wetted_fraction = 1;
  s.fault = v.fault;
  s.fault_time = v.fault_time;
  s.fault_value = v.fault_value;
  return s;
}

double HydrodynamicsFleet::KineticEnergy(int vehicle) const {
  const VehicleState s = state(vehicle);
  return internal::KineticEnergy(impl_->constants, s.nu, s.nu_r);
}

void HydrodynamicsFleet::debugDraw(btIDebugDraw* drawer) {
  if (drawer == nullptr) return;
  const VehicleModel& model = impl_->compiled.model();
  const double radius = 0.1 * std::cbrt(model.hydrostatics.displaced_volume);
  for (int i = 0; i < size(); ++i) {
    const VehicleState s = state(i);
    drawer->drawSphere(ToBullet(s.PointWorld(s.center_of_gravity)), btScalar(radius),
                       btVector3(1, 0.2f, 0.2f));
    drawer->drawSphere(ToBullet(s.PointWorld(s.center_of_buoyancy)), btScalar(radius),
                       btVector3(0.2f, 0.4f, 1));
  }
}

namespace {
// The four bodies' pose and velocity from Bullet into the lanes (world frame W: the rotation
// R_WB, l.R_WB[i + 3 * j] = R_WB(i, j), the origin p_WB, the velocities v_W and ω_W). Every
// conversion is exact (float to double, or double to double), so the lanes hold the same bits
// however they are gathered.
#if !defined(BT_USE_DOUBLE_PRECISION) && defined(__SSE2__)
// Float Bullet: a btVector3 is four floats (x, y, z, padding) in 16 bytes. Four of them are
// transposed in SSE registers and converted two at a time, instead of one element at a time.
inline void Gather3(const btVector3& a, const btVector3& b, const btVector3& c, const btVector3& d,
                    Pack4* x, Pack4* y, Pack4* z) {
  const __m128 ra = _mm_loadu_ps(a.m_floats), rb = _mm_loadu_ps(b.m_floats);
  const __m128 rc = _mm_loadu_ps(c.m_floats), rd = _mm_loadu_ps(d.m_floats);
  const __m128 xy_ab = _mm_unpacklo_ps(ra, rb);  // xa xb ya yb
  const __m128 xy_cd = _mm_unpacklo_ps(rc, rd);  // xc xd yc yd
  const __m128 z_ab = _mm_unpackhi_ps(ra, rb);   // za zb (padding)
  const __m128 z_cd = _mm_unpackhi_ps(rc, rd);   // zc zd (padding)
  double* px = reinterpret_cast<double*>(x);
  double* py = reinterpret_cast<double*>(y);
  double* pz = reinterpret_cast<double*>(z);
  _mm_storeu_pd(px, _mm_cvtps_pd(xy_ab));
  _mm_storeu_pd(px + 2, _mm_cvtps_pd(xy_cd));
  _mm_storeu_pd(py, _mm_cvtps_pd(_mm_movehl_ps(xy_ab, xy_ab)));
  _mm_storeu_pd(py + 2, _mm_cvtps_pd(_mm_movehl_ps(xy_cd, xy_cd)));
  _mm_storeu_pd(pz, _mm_cvtps_pd(z_ab));
  _mm_storeu_pd(pz + 2, _mm_cvtps_pd(z_cd));
}

void GatherKinematics(const btRigidBody* const body[kLanes], SubstepLanes<Pack4>* l) {
  static_assert(kLanes == 4, "Gather3 transposes four bodies");
  const btTransform& X0 = body[0]->getWorldTransform();
  const btTransform& X1 = body[1]->getWorldTransform();
  const btTransform& X2 = body[2]->getWorldTransform();
  const btTransform& X3 = body[3]->getWorldTransform();
  for (int i = 0; i < 3; ++i) {  // row i of R_WB
    Gather3(X0.getBasis()[i], X1.getBasis()[i], X2.getBasis()[i], X3.getBasis()[i], &l->R_WB[i],
            &l->R_WB[i + 3], &l->R_WB[i + 6]);
  }
  Gather3(X0.getOrigin(), X1.getOrigin(), X2.getOrigin(), X3.getOrigin(), &l->p_WB[0], &l->p_WB[1],
          &l->p_WB[2]);
  Gather3(body[0]->getLinearVelocity(), body[1]->getLinearVelocity(), body[2]->getLinearVelocity(),
          body[3]->getLinearVelocity(), &l->v_W[0], &l->v_W[1], &l->v_W[2]);
  Gather3(body[0]->getAngularVelocity(), body[1]->getAngularVelocity(),
          body[2]->getAngularVelocity(), body[3]->getAngularVelocity(), &l->w_W[0], &l->w_W[1],
          &l->w_W[2]);
}
#else
// Double Bullet (or no SSE2): the elements one at a time.
void GatherKinematics(const btRigidBody* const body[kLanes], SubstepLanes<Pack4>* l) {
  for (int lane = 0; lane < kLanes; ++lane) {
    const btTransform& X_WB = body[lane]->getWorldTransform();
    const btMatrix3x3& R = X_WB.getBasis();
    const btVector3& v_W = body[lane]->getLinearVelocity();
    const btVector3& w_W = body[lane]->getAngularVelocity();
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) l->R_WB[i + 3 * j][lane] = double(R[i][j]);
      l->p_WB[j][lane] = double(X_WB.getOrigin()[j]);
      l->v_W[j][lane] = double(v_W[j]);
      l->w_W[j][lane] = double(w_W[j]);
    }
  }
}
#endif
}  // namespace

void HydrodynamicsFleet::updateAction(btCollisionWorld*, btScalar bullet_dt) {
  using Reading = internal::VelocityShadow::Reading;
  const double dt = double(bullet_dt);
  if (!(dt > 0)) return;
  Impl& f = *impl_;
  internal::SubstepConstants& c = f.constants;
  f.compiled.SetDampingScale(dt, 1.0, &f.scaled, &c);
  const Matrix3& R_WN = water_.ned().R_WN();
  const int count = int(f.vehicles.size());
  SubstepLanes<Pack4> l;
  Reading readings[kLanes];
  const std::uint64_t revision = water_.current_revision();
  const ModelLimits& limits = f.compiled.model().limits;
  const bool still_water = revision == f.memory_revision;
  // A uniform current is the same at every depth: read it once.
  const bool uniform = water_.settings().current.profile.empty();
  Pack4 uniform_current_W[3] = {};
  if (uniform) {
    const Vector3 current_W = R_WN * water_.CurrentNed(0.0);
    for (int i = 0; i < 3; ++i) uniform_current_W[i] = internal::Splat<Pack4>(current_W[i]);
  }
  for (int first = 0; first < count; first += kLanes) {
    Impl::Group& g = f.groups[size_t(first / kLanes)];
    // Gather four bodies into the lanes; a last, partial group repeats its last vehicle, read as
    // Bullet holds it (its lanes of the group hold nobody's shadow).
    const int used = count - first < kLanes ? count - first : kLanes;
    internal::Mask4 own = {};
    const btRigidBody* bodies[kLanes];
    for (int lane = 0; lane < kLanes; ++lane)
      bodies[lane] = f.vehicles[size_t(first + (lane < used ? lane : used - 1))].body;
    GatherKinematics(bodies, &l);
    for (int lane = 0; lane < kLanes; ++lane) {
      const Impl::Vehicle& v = f.vehicles[size_t(first + (lane < used ? lane : used - 1))];
      // VelocityShadow::Read: Bullet's velocity, and whether it is still what was stored.
      const btVector3& v_W = v.body->getLinearVelocity();
      const btVector3& w_W = v.body->getAngularVelocity();
      const bool same =
          internal::SameBits(v_W, v.stored_v_W) && internal::SameBits(w_W, v.stored_w_W);
      readings[lane] = !(lane < used && v.shadow_valid) ? Reading::kBullet
                       : same                           ? Reading::kOwn
                                                        : Reading::kOutside;
      own[lane] = readings[lane] == Reading::kOwn ? -1 : 0;
    }
    // The shadow's velocity where Bullet holds what it stored, the inputs, the kinematics, and
    // ν from the shadow (kOwn), four at a time.
    f.kernels.read(c, g, own, &l);
    // kOutside: outside changes re-mapped through M, one lane at a time.
    for (int lane = 0; lane < used; ++lane) {
      if (readings[lane] != Reading::kOutside) continue;
      SubstepLanes<double> one;
      for (int i = 0; i < 9; ++i) {
        one.R_WB[i] = l.R_WB[i][lane];
        one.R_WS[i] = l.R_WS[i][lane];
      }
      for (int i = 0; i < 3; ++i) {
        one.p_BoO_W[i] = l.p_BoO_W[i][lane];
        one.v_W[i] = l.v_W[i][lane];
        one.w_W[i] = l.w_W[i][lane];
      }
      internal::ResolveVelocity(f.Shadow(first + lane), readings[lane], c, &one);
      for (int i = 0; i < 6; ++i) l.nu[i][lane] = one.nu[i];
    }
    // The current at each vehicle's depth.
    if (uniform) {
      for (int i = 0; i < 3; ++i) l.current_W[i] = uniform_current_W[i];
    } else {
      for (int lane = 0; lane < kLanes; ++lane) {
        const Vector3 current_W = R_WN * water_.CurrentNed(l.position_ned[2][lane]);
        for (int i = 0; i < 3; ++i) l.current_W[i][lane] = current_W[i];
      }
    }
    // The water's acceleration, as the action meets it (AddCurrentAcceleration); in still water
    // only the reading is remembered (below).
    if (!still_water || !internal::All(g.memory_valid)) {
      for (int lane = 0; lane < used; ++lane) {
        internal::CurrentMemory memory;
        for (int i = 0; i < 3; ++i) memory.current_W[i] = g.memory_current_W[i][lane];
        memory.depth = g.memory_depth[lane];
        memory.revision = f.memory_revision;
        memory.valid = g.memory_valid[lane] != 0;
        double R_WS[9], current_W[3], tau[6];
        for (int i = 0; i < 9; ++i) R_WS[i] = l.R_WS[i][lane];
        for (int i = 0; i < 3; ++i) current_W[i] = l.current_W[i][lane];
        for (int i = 0; i < 6; ++i) tau[i] = l.tau[i][lane];
        internal::AddCurrentAcceleration(c, water_, dt, R_WS, current_W, l.position_ned[2][lane],
                                         &memory, tau);
        for (int i = 0; i < 6; ++i) l.tau[i][lane] = tau[i];
      }
    }
    // The step, and what persists of it (the current's memory too).
    f.kernels.step(c, &l, &g);
    const internal::Mask4 ok = l.ok;
    // The run-time fault check (the action's CheckLimits; the kernel compared four at a time),
    // lane by lane only on a fault.
    if (!internal::All(l.within_limits)) {
      for (int lane = 0; lane < used; ++lane) {
        Impl::Vehicle& v = f.vehicles[size_t(first + lane)];
        if (l.within_limits[lane] != 0 || v.fault != StateFault::kNone) continue;
        double speed2 = 0, rate2 = 0;
        for (int i = 0; i < 3; ++i) {
          speed2 += l.nu_r_next[i][lane] * l.nu_r_next[i][lane];
          rate2 += l.nu_r_next[3 + i][lane] * l.nu_r_next[3 + i][lane];
        }
        const double speed = std::sqrt(speed2), rate = std::sqrt(rate2);
        v.fault_time = water_.time();
        if (ok[lane] == 0 || !std::isfinite(speed) || !std::isfinite(rate)) {
          v.fault = StateFault::kNonFinite;
          v.fault_value = 0;
        } else if (!(speed <= limits.max_speed)) {
          v.fault = StateFault::kSpeed;
          v.fault_value = speed;
        } else {
          v.fault = StateFault::kAngularRate;
          v.fault_value = rate;
        }
      }
    }
    const btVector3 one(1, 1, 1);
    for (int lane = 0; lane < used; ++lane) {
      if (ok[lane] == 0) continue;
      Impl::Vehicle& v = f.vehicles[size_t(first + lane)];
      v.body->applyCentralImpulse(btVector3(btScalar(l.impulse_W[0][lane]),
                                            btScalar(l.impulse_W[1][lane]),
                                            btScalar(l.impulse_W[2][lane])));
      v.body->applyTorqueImpulse(btVector3(btScalar(l.angular_impulse_W[0][lane]),
                                           btScalar(l.angular_impulse_W[1][lane]),
                                           btScalar(l.angular_impulse_W[2][lane])));
      // VelocityShadow::Remember, the Bullet side.
      v.stored_v_W = v.body->getLinearVelocity();
      v.stored_w_W = v.body->getAngularVelocity();
      v.shadow_valid = internal::SameBits(v.body->getLinearFactor(), one) &&
                       internal::SameBits(v.body->getAngularFactor(), one);
    }
  }
  f.memory_revision = revision;
}

}  // namespace avalon
