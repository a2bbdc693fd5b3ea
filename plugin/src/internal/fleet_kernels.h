// The fleet's four-lane substep, compiled once per instruction set: hydrodynamics_fleet.cc (the
// baseline build) picks one set at run time.
#pragma once

#include "internal/substep.h"

namespace avalon::internal {

/// What persists between substeps for four vehicles of a fleet, in lanes: vehicle i is lane i % 4
/// of group i / 4. The inputs are set by commands; ν_r and the current are the last substep's.
/// Aligned to 32 bytes in every translation unit, as SubstepLanes (substep.h).
struct alignas(32) FleetGroup {
  Pack4 controls[kSubstepControls] = {};
  Pack4 wrench[6] = {};
  Pack4 nu_r[6] = {};
  Pack4 current_S[3] = {};
  // The velocity shadow's doubles (VelocityShadow: v_W, w_W, nu_r, current_W; has_nu_r is always
  // true once valid).
  Pack4 shadow_v_W[3] = {};
  Pack4 shadow_w_W[3] = {};
  Pack4 shadow_nu_r[6] = {};
  Pack4 shadow_current_W[3] = {};
  // The current's memory (CurrentMemory); its revision is the fleet's, the same for every vehicle
  // that has had a substep.
  Pack4 memory_current_W[3] = {};
  Pack4 memory_depth = {};
  Mask4 memory_valid = {};
};

struct FleetKernels {
  /// The reading of a group whose R_WB, p_WB, v_W and w_W hold Bullet's values: in the lanes of
  /// `own` (Bullet still holds what the last substep gave) the shadow's velocity; the group's
  /// controls and wrench; ReadKinematics; and in the lanes of `own` ν from the shadow's ν_r⁺ and
  /// current (VelocityShadow, ResolveVelocity).
  void (*read)(const SubstepConstants& c, const FleetGroup& g, const Mask4& own,
               SubstepLanes<Pack4>* l);
  /// RelativeVelocity, Step and CheckWithinLimits, then what persists: ν_r, the current in S and,
  /// in the lanes whose step was finite, the shadow (the others keep the velocity they were read
  /// with); the current's memory (the current read now).
  void (*step)(const SubstepConstants& c, SubstepLanes<Pack4>* l, FleetGroup* g);
  const char* instruction_set;
};

#if defined(AVALON_FLEET_AVX)
// hydrodynamics_fleet_avx.cc: call only when the processor has AVX.
void ReadFleetGroupAvx(const SubstepConstants& c, const FleetGroup& g, const Mask4& own,
                       SubstepLanes<Pack4>* l);
void StepFleetGroupAvx(const SubstepConstants& c, SubstepLanes<Pack4>* l, FleetGroup* g);
#endif

namespace {  // internal linkage, as substep.h: one copy per instruction set

inline void ReadFleetGroup(const SubstepConstants& c, const FleetGroup& g, const Mask4& own,
                           SubstepLanes<Pack4>* l) {
  for (int i = 0; i < 3; ++i) {
    l->v_W[i] = Select(own, g.shadow_v_W[i], l->v_W[i]);
    l->w_W[i] = Select(own, g.shadow_w_W[i], l->w_W[i]);
  }
  for (int i = 0; i < kSubstepControls; ++i) l->controls[i] = g.controls[i];
  for (int i = 0; i < 6; ++i) l->tau[i] = g.wrench[i];
  ReadKinematics(c, l);
  // kOwn: the shadow's body-frame ν_r⁺ plus its current in S.
  Pack4 current_S[3];
  MultiplyTransposed3(l->R_WS, g.shadow_current_W, current_S);
  for (int i = 0; i < 3; ++i) {
    l->nu[i] = Select(own, g.shadow_nu_r[i] + current_S[i], l->nu[i]);
    l->nu[3 + i] = Select(own, g.shadow_nu_r[3 + i], l->nu[3 + i]);
  }
}

inline void StepFleetGroup(const SubstepConstants& c, SubstepLanes<Pack4>* l, FleetGroup* g) {
  RelativeVelocity(l);
  Step(c, l);
  CheckWithinLimits(c, l);
  for (int i = 0; i < 3; ++i) {
    g->memory_current_W[i] = l->current_W[i];
    g->current_S[i] = l->current_S[i];
  }
  g->memory_depth = l->position_ned[2];
  g->memory_valid = Mask4{-1, -1, -1, -1};
  if (All(l->ok)) {  // the common case: every lane's step was finite
    for (int i = 0; i < 3; ++i) {
      g->shadow_v_W[i] = l->v_next_W[i];
      g->shadow_w_W[i] = l->w_next_W[i];
      g->shadow_current_W[i] = l->current_W[i];
    }
    for (int i = 0; i < 6; ++i) g->nu_r[i] = g->shadow_nu_r[i] = l->nu_r_next[i];
    return;
  }
  const Mask4 ok = l->ok;
  for (int i = 0; i < 3; ++i) {
    g->shadow_v_W[i] = Select(ok, l->v_next_W[i], g->shadow_v_W[i]);
    g->shadow_w_W[i] = Select(ok, l->w_next_W[i], g->shadow_w_W[i]);
    g->shadow_current_W[i] = Select(ok, l->current_W[i], g->shadow_current_W[i]);
  }
  for (int i = 0; i < 6; ++i) {
    g->nu_r[i] = Select(ok, l->nu_r_next[i], l->nu_r[i]);
    g->shadow_nu_r[i] = Select(ok, l->nu_r_next[i], g->shadow_nu_r[i]);
  }
}

}  // namespace
}  // namespace avalon::internal
