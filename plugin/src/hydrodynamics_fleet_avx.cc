// The fleet's substep compiled for AVX: this file alone is built with -mavx (and without FMA, so
// that a lane computes exactly what the one-vehicle action computes: internal/lanes.h).
// hydrodynamics_fleet.cc calls these when the processor has AVX.
#include "internal/fleet_kernels.h"

#include "internal/substep.h"

namespace avalon::internal {

void ReadFleetGroupAvx(const SubstepConstants& c, const FleetGroup& g, const Mask4& own,
                       SubstepLanes<Pack4>* l) {
  ReadFleetGroup(c, g, own, l);
}

void StepFleetGroupAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l, FleetGroup* g) {
  StepFleetGroup(c, l, g);
}

}  // namespace avalon::internal
