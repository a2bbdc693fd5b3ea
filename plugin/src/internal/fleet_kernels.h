// The fleet's four-lane substep, compiled once per instruction set: hydrodynamics_fleet.cc (the
// baseline build) picks one set at run time.
#pragma once

#include "internal/substep.h"

namespace avalon::internal {

struct FleetKernels {
  void (*read_kinematics)(const SubstepConstants& c, SubstepLanes<Pack4>* l);
  /// RelativeVelocity, Step, then CheckWithinLimits.
  void (*step)(const SubstepConstants& c, SubstepLanes<Pack4>* l);
  const char* instruction_set;
};

#if defined(AVALON_FLEET_AVX)
// hydrodynamics_fleet_avx.cc: call only when the processor has AVX.
void ReadKinematicsAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l);
void StepAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l);
#endif

}  // namespace avalon::internal
