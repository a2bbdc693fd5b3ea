// The fleet's substep compiled for AVX: this file alone is built with -mavx (and without FMA, so
// that a lane computes exactly what the one-vehicle action computes: internal/lanes.h).
// hydrodynamics_fleet.cc calls these when the processor has AVX.
#include "internal/fleet_kernels.h"

#include "internal/substep.h"

namespace avalon::internal {

void ReadKinematicsAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l) { ReadKinematics(c, l); }

void StepAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l) {
  RelativeVelocity(l);
  Step(c, l);
  CheckWithinLimits(c, l);
}

}  // namespace avalon::internal
