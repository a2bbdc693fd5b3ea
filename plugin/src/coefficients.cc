#include "avalon/coefficients.h"

#include <cctype>
#include <cmath>
#include <string>

namespace avalon {
namespace {

int OutputIndex(char c) {
  switch (std::toupper(static_cast<unsigned char>(c))) {
    case 'X':
      return kSurge;
    case 'Y':
      return kSway;
    case 'Z':
      return kHeave;
    case 'K':
      return kRoll;
    case 'M':
      return kPitch;
    case 'N':
      return kYaw;
    default:
      return -1;
  }
}

int VelocityIndex(char c) {
  switch (c) {
    case 'u':
      return 0;
    case 'v':
      return 1;
    case 'w':
      return 2;
    case 'p':
      return 3;
    case 'q':
      return 4;
    case 'r':
      return 5;
    default:
      return -1;
  }
}

int ControlIndex(char c) {
  switch (c) {
    case 'r':
      return kRudder;
    case 's':
      return kSternPlane;
    case 'b':
      return kBowPlane;
    default:
      return -1;
  }
}

// The velocities that share a motion plane with each force or moment: a repeated velocity of the
// same plane is a drag term v|v|, any other repeated velocity a signed product (coefficients.h).
bool SamePlane(int output, int velocity) {
  switch (output) {
    case kSurge:
      return velocity == 0;
    case kSway:
    case kYaw:
      return velocity == 1 || velocity == 5;
    case kHeave:
    case kPitch:
      return velocity == 2 || velocity == 4;
    case kRoll:
      return velocity == 3;
    default:
      return false;
  }
}

bool IsAngular(int velocity) { return velocity >= 3; }

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool ParseCoefficientName(std::string_view name, ParsedCoefficient* parsed, std::string* error) {
  *parsed = ParsedCoefficient{};
  if (name.empty()) return Fail(error, "empty coefficient name");
  const int output = OutputIndex(name[0]);
  if (output < 0) return Fail(error, "a coefficient name starts with X, Y, Z, K, M or N");
  const bool long_form = std::islower(static_cast<unsigned char>(name[0])) != 0;

  // Normalise the rest: lower case, no separators, the combining dot (U+0307) as "dot".
  std::string rest;
  for (size_t i = 1; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c == 0xCC && i + 1 < name.size() && static_cast<unsigned char>(name[i + 1]) == 0x87) {
      rest += "dot";
      ++i;
    } else if (c == '_') {
      continue;
    } else {
      rest += char(std::tolower(c));
    }
  }

  HydroTerm& term = parsed->term;
  term.output = Dof(output);
  term.coefficient = 1.0;
  term.name = std::string(name);

  if (long_form && rest == "res") {
    // Zehner's axial resistance: X -= xres·u|u|.
    term.coefficient = -1.0;
    term.factors[0] = {TermFactor::Kind::kVelocity, 0};
    term.factors[1] = {TermFactor::Kind::kAbsVelocity, 0};
    term.factor_count = 2;
    parsed->velocity_factors = 2;
    return true;
  }

  // Added-mass derivative: one velocity and "dot", before or after it.
  if (rest.size() == 4 && (rest.compare(1, 3, "dot") == 0 || rest.compare(0, 3, "dot") == 0)) {
    const char v = rest.compare(1, 3, "dot") == 0 ? rest[0] : rest[3];
    const int velocity = VelocityIndex(v);
    if (velocity < 0)
      return Fail(error, "'" + std::string(1, v) + "' is not a velocity (u v w p q r)");
    parsed->kind = ParsedCoefficient::Kind::kAddedMass;
    parsed->added_row = output;
    parsed->added_col = velocity;
    parsed->angular_factors = IsAngular(velocity) ? 1 : 0;
    return true;
  }

  // Factors: velocities, |velocity|, "abs" + velocity, "d" + control letter.
  int velocities = 0, controls = 0;
  auto add = [&](TermFactor factor) {
    if (term.factor_count >= HydroTerm::kMaxFactors) return false;
    term.factors[term.factor_count++] = factor;
    return true;
  };
  for (size_t i = 0; i < rest.size();) {
    bool ok = true;
    if (rest[i] == '|') {
      const int velocity =
          i + 2 < rest.size() && rest[i + 2] == '|' ? VelocityIndex(rest[i + 1]) : -1;
      if (velocity < 0) return Fail(error, "'|' must enclose one velocity, as in |u|");
      ok = add({TermFactor::Kind::kAbsVelocity, std::uint8_t(velocity)});
      ++velocities;
      i += 3;
    } else if (rest.compare(i, 3, "abs") == 0 && i + 3 < rest.size() &&
               VelocityIndex(rest[i + 3]) >= 0) {
      ok = add({TermFactor::Kind::kAbsVelocity, std::uint8_t(VelocityIndex(rest[i + 3]))});
      ++velocities;
      i += 4;
    } else if (rest[i] == 'd') {
      const int control = i + 1 < rest.size() ? ControlIndex(rest[i + 1]) : -1;
      if (control < 0)
        return Fail(error, "controls are dr (rudder), ds (stern plane), db (bow plane)");
      ok = add({TermFactor::Kind::kControl, std::uint8_t(control)});
      ++controls;
      i += 2;
    } else if (VelocityIndex(rest[i]) >= 0) {
      ok = add({TermFactor::Kind::kVelocity, std::uint8_t(VelocityIndex(rest[i]))});
      ++velocities;
      i += 1;
    } else {
      return Fail(error, "unexpected '" + std::string(1, rest[i]) +
                             "': factors are u v w p q r, |v|, absv, dr ds db, or a 'dot' suffix");
    }
    if (!ok) return Fail(error, "more than " + std::to_string(HydroTerm::kMaxFactors) + " factors");
  }
  if (velocities + controls == 0) return Fail(error, "a coefficient needs at least one factor");

  // Compact drag form: a repeated plain velocity of the force's own plane means v|v|. A repeated
  // u in a control term is the fin's dynamic pressure, u|u| (Prestero's Yuudr, Zuuds, Muuds,
  // Nuudr), as in the long form and ControlSurface: the lift reverses when the vehicle goes astern.
  for (int i = 0; i + 1 < term.factor_count; ++i) {
    TermFactor& a = term.factors[i];
    TermFactor& b = term.factors[i + 1];
    const bool fin_speed = a.index == 0 && controls > 0;
    if (a.kind == TermFactor::Kind::kVelocity && b.kind == TermFactor::Kind::kVelocity &&
        a.index == b.index && (SamePlane(output, a.index) || fin_speed)) {
      b.kind = TermFactor::Kind::kAbsVelocity;
      ++i;
    }
  }

  // Gertler-Hagen long form: implicit forward-speed factors.
  if (long_form) {
    TermFactor implicit[2];
    int implicit_count = 0;
    if (velocities == 1) {
      implicit[implicit_count++] = {TermFactor::Kind::kVelocity, 0};
    } else if (velocities == 0) {
      implicit[implicit_count++] = {TermFactor::Kind::kVelocity, 0};
      implicit[implicit_count++] = {TermFactor::Kind::kAbsVelocity, 0};
    }
    if (term.factor_count + implicit_count > HydroTerm::kMaxFactors) {
      return Fail(error, "too many factors with the implicit forward speed");
    }
    for (int i = term.factor_count - 1; i >= 0; --i)
      term.factors[i + implicit_count] = term.factors[i];
    for (int i = 0; i < implicit_count; ++i) term.factors[i] = implicit[i];
    term.factor_count = std::uint8_t(term.factor_count + implicit_count);
    velocities += implicit_count;
  }

  parsed->velocity_factors = velocities;
  for (int i = 0; i < term.factor_count; ++i) {
    const TermFactor& f = term.factors[i];
    if (f.kind != TermFactor::Kind::kControl && IsAngular(f.index)) ++parsed->angular_factors;
  }
  return true;
}

double DimensionalizePrime(const ParsedCoefficient& parsed, double prime_value, double density,
                           double length) {
  const Dof output = parsed.kind == ParsedCoefficient::Kind::kAddedMass ? Dof(parsed.added_row)
                                                                        : parsed.term.output;
  int power = 2 + parsed.angular_factors + (output >= kRoll ? 1 : 0);
  if (parsed.kind == ParsedCoefficient::Kind::kAddedMass) power += 1;
  return prime_value * 0.5 * density * std::pow(length, power);
}

}  // namespace avalon
