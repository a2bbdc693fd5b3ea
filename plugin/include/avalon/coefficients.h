// Hydrodynamic coefficients named as the literature names them, turned into terms of the model.
//
// A coefficient such as Yuv contributes the term  Y += Yuv · u · v  to the generalised force,
// with velocities relative to the water in the SNAME frame S (x forward, y starboard, z down).
// docs/coefficients.md gives the full grammar; in short:
//   - the first letter is the force or moment: X Y Z K M N;
//   - then velocity factors u v w p q r, each optionally written |v| for its absolute value
//     ("Xu|u|" is Xu|u| · u·|u|; "Xuabsu" is the same, gz-sim style);
//   - control factors are "d" + a letter: dr (rudder), ds (stern plane), db (bow plane), ...;
//   - a repeated velocity in compact form ("Yvv", "Mqq") means v|v| when the velocity belongs to
//     the same motion plane as the force (X:u; Y,N:v,r; Z,M:w,q; K:p), otherwise the signed
//     product (Prestero's Xqq is Xqq·q², Healey's Zvv is Zvv·v²); a repeated u in a term with
//     controls is always u|u| (Yuudr ⇒ Y += Yuudr·u|u|·δr), so fin lift reverses astern;
//   - "dot" after one velocity names an added-mass derivative ("Yrdot" = Y_ṙ), which goes into
//     the added-mass matrix (M_A = -[X_u̇ ...]) rather than into the terms;
//   - a lower-case first letter is the Gertler-Hagen long form of Zehner's thesis (Table 2,
//     Appendix C): a term with one velocity carries an implicit u (zw ⇒ Z += zw·u·w), a term with
//     controls and no velocity an implicit u|u| (zds ⇒ Z += zds·u|u|·δs), and `xres` is the
//     thesis's axial resistance, X -= xres·u|u|.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "avalon/types.h"

namespace avalon {

/// One factor of a term: a velocity (ν index 0..5) or a control input, possibly in |·|.
struct TermFactor {
  enum class Kind : std::uint8_t { kVelocity, kAbsVelocity, kControl };
  Kind kind = Kind::kVelocity;
  std::uint8_t index = 0;  ///< ν index for velocities; control slot (ControlSlot) for controls
};

/// Control inputs a term may use, as angles [rad] or normalised commands.
enum ControlSlot : std::uint8_t {
  kRudder = 0,      ///< δr, "dr"
  kSternPlane = 1,  ///< δs, "ds"
  kBowPlane = 2,    ///< δb, "db"
  kControlSlots = 3
};

/// A term  τ[output] += coefficient · Π factors  (dimensional, SI).
struct HydroTerm {
  static constexpr int kMaxFactors = 4;
  Dof output = kSurge;
  double coefficient = 0;
  std::uint8_t factor_count = 0;
  std::array<TermFactor, kMaxFactors> factors{};
  std::string name;  ///< as written in the vehicle file, for diagnostics
};

/// What a coefficient name means.
struct ParsedCoefficient {
  enum class Kind { kTerm, kAddedMass };
  Kind kind = Kind::kTerm;
  HydroTerm term;     ///< for kTerm (coefficient left at 1 × any implicit sign)
  int added_row = 0;  ///< for kAddedMass: M_A(row, col) = -coefficient
  int added_col = 0;
  /// Number of angular-rate factors, counting "dot" velocities; used for prime-system scaling.
  int angular_factors = 0;
  int velocity_factors = 0;  ///< velocity factors including implicit ones (prime terms need 2)
};

/// Parses a coefficient name. Returns false, with a reason in *error, when the name is not a
/// coefficient this grammar knows.
bool ParseCoefficientName(std::string_view name, ParsedCoefficient* parsed, std::string* error);

/// Dimensional value of a Gertler-Hagen prime-system coefficient: value · ½ρL^k, with
/// k = 2 + (angular factors) + (1 for a moment) + (1 for an added-mass derivative).
double DimensionalizePrime(const ParsedCoefficient& parsed, double prime_value, double density,
                           double length);

}  // namespace avalon
