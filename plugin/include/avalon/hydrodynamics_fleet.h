// HydrodynamicsFleet: many Bullet bodies that are the same vehicle, stepped together.
//
//   avalon::HydrodynamicsFleet fleet(model, water);
//   for (btRigidBody* body : bodies) fleet.Add(body);
//   world->addAction(&water);  // only needed for a time-varying current
//   world->addAction(&fleet);
//
// Every vehicle of a fleet moves exactly as it would under its own HydrodynamicsAction with the
// same model and water, bit for bit: the fleet runs the action's substep (equations and frames in
// hydrodynamics_action.h), four vehicles at a time in the lanes of one vector register
// (docs/integration.md, "Fleets"). It is for swarms, schools and traffic: on an AVX processor a
// thousand vehicles cost under a third of what a thousand actions do.
//
// What a fleet leaves out, and an action has: effectors (actuators, ballast, payloads, the skirt),
// hulls that break the surface (every vehicle is always submerged, the model's ∇ and CB), the
// per-term diagnostics (wrenches()) and the force arrows of debugDraw (it draws each CG and CB).
// Instead each vehicle takes the model's
// control inputs (δr, δs, δb) and a wrench held until changed: a propeller's thrust, a
// controller's output. A vehicle that needs more gets an action of its own in the same world.
//
// Lifetime: as HydrodynamicsAction's (hydrodynamics_action.h). The fleet never owns a body and
// its destructor touches none, so bodies, fleet, water and world may go in any order; Remove()
// hands a body back to go on simulating it without the fleet.
//
// Frames: W the Bullet world, S the SNAME body frame (x forward, y starboard, z down) about the
// vehicle's reference point O, N the water's NED frame (frames.h).
#pragma once

#include <memory>

#include <BulletDynamics/Dynamics/btActionInterface.h>

#include "avalon/coefficients.h"
#include "avalon/types.h"
#include "avalon/vehicle_model.h"
#include "avalon/vehicle_state.h"

class btRigidBody;

namespace avalon {

class Water;

class HydrodynamicsFleet : public btActionInterface {
 public:
  /// The instruction set of the substep. kBest is AVX when the processor has it (x86-64), else
  /// the baseline (SSE2 on x86-64). The results are the same bit for bit; kBaseline is for tests.
  enum class InstructionSet { kBest, kBaseline };

  /// @param water must outlive the fleet. Throws std::invalid_argument for an invalid model.
  HydrodynamicsFleet(const VehicleModel& model, const Water& water,
                     InstructionSet instruction_set = InstructionSet::kBest);
  /// Touches neither the bodies nor the water (any may already be gone), as ~HydrodynamicsAction:
  /// Remove() a vehicle first to keep simulating its body without the fleet.
  ~HydrodynamicsFleet() override;
  HydrodynamicsFleet(const HydrodynamicsFleet&) = delete;
  HydrodynamicsFleet& operator=(const HydrodynamicsFleet&) = delete;

  /// Makes a body a vehicle of the fleet, as the HydrodynamicsAction constructor does (mass and
  /// inertia, gravity, damping, gyroscopic term, sleeping). The body's origin is the vehicle's
  /// nominal CG (frames.h); it is not owned. Returns the vehicle's index. Throws
  /// std::invalid_argument if the body is null, static, or already in the fleet.
  int Add(btRigidBody* body);
  /// Hands vehicle i's body back, as HydrodynamicsAction::Release() does (its flags and Bullet's
  /// gravity), and returns it; the last vehicle takes index i. Throws std::out_of_range for no
  /// such vehicle.
  btRigidBody* Remove(int vehicle);
  int size() const;
  btRigidBody* body(int vehicle) const;
  const VehicleModel& model() const;
  const Water& water() const { return water_; }

  /// Sets a control input of vehicle i used by the model's coefficient terms [rad].
  /// Throws std::invalid_argument for a non-finite value or no such slot, std::out_of_range for
  /// no such vehicle.
  void SetControl(int vehicle, ControlSlot slot, double value);
  double control(int vehicle, ControlSlot slot) const;
  /// Sets the wrench on vehicle i about O in S [N, N·m], applied every substep until changed (an
  /// effector's wrench in an action). Throws std::invalid_argument for a non-finite value.
  void SetWrench(int vehicle, const Wrench& wrench_S);
  Wrench wrench(int vehicle) const;

  /// State of vehicle i after the last substep (pose at the end of the substep, velocity after
  /// the fleet's update), as HydrodynamicsAction::state() gives it; before the first substep, the
  /// body as it was given. Computed on each call from the body's pose.
  VehicleState state(int vehicle) const;
  /// Kinetic energy of vehicle i's body and entrained water, as HydrodynamicsAction's [J].
  double KineticEnergy(int vehicle) const;
  /// The instruction set the substep runs on: "AVX" (four lanes in one register) or "baseline"
  /// (on x86-64, two SSE2 registers).
  const char* instruction_set() const;

  // btActionInterface
  void updateAction(btCollisionWorld* world, btScalar dt) override;
  /// Draws each vehicle's CG (red) and CB (blue), as HydrodynamicsAction::debugDraw does.
  void debugDraw(btIDebugDraw* drawer) override;

 private:
  struct Impl;  // hydrodynamics_fleet.cc
  const Water& water_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace avalon
