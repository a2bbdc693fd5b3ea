#include "avalon/added_mass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Carlson's symmetric elliptic integral of the second kind,
//   R_D(x, y, z) = 3/2 ∫0^∞ dt / ((t + z)^{3/2} √((t + x)(t + y))),
// by the duplication theorem (Carlson 1995, Numer. Algorithms 10, §2): each step maps
// (x, y, z) → ((x+λ)/4, (y+λ)/4, (z+λ)/4) and the remainder is a fifth-order series.
double CarlsonRD(double x, double y, double z) {
  double sum = 0.0;
  double scale = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * (sy + sz) + sy * sz;
    const double mean = (x + y + 3.0 * z) / 5.0;
    const double dx = (mean - x) / mean, dy = (mean - y) / mean, dz = (mean - z) / mean;
    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) < 1e-4) {
      // Series of Carlson (1995) eq. 2.29, truncated after fifth-order terms (error ~ 1e-24).
      const double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6.0 * eb, ee = ed + 2.0 * ec;
      const double series = 1.0 + ed * (-3.0 / 14.0 + 9.0 / 88.0 * ed - 9.0 / 52.0 * dz * ee) +
                            dz * (ee / 6.0 + dz * (-9.0 / 22.0 * ec + dz * 3.0 / 26.0 * ea));
      return 3.0 * sum + scale * series / (mean * std::sqrt(mean));
    }
    sum += scale / (sz * (z + lambda));
    scale *= 0.25;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
  }
  return 3.0 * sum;  // not reached for positive arguments
}

void CheckPositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite");
  }
}

// Rotational added inertia about one axis of an ellipsoid (Lamb 1932 §373, Imlay 1961 eq. 37):
// for rotation about x with the other semi-axes b, c and integrals β0, γ0.
double RotationalTerm(double mass, double b, double c, double beta0, double gamma0) {
  const double d = b * b - c * c;
  if (std::abs(d) <= 1e-12 * (b * b + c * c)) return 0.0;  // body of revolution about this axis
  return mass / 5.0 * d * d * (gamma0 - beta0) / (2.0 * d + (b * b + c * c) * (beta0 - gamma0));
}

}  // namespace

LambIntegrals ComputeLambIntegrals(double a, double b, double c) {
  CheckPositive(a, "semi-axis a");
  CheckPositive(b, "semi-axis b");
  CheckPositive(c, "semi-axis c");
  // α0 = abc ∫0^∞ dλ / ((a²+λ) Δ), Δ = √((a²+λ)(b²+λ)(c²+λ)) = (2/3) abc R_D(b², c², a²).
  const double abc = a * b * c, a2 = a * a, b2 = b * b, c2 = c * c;
  LambIntegrals out;
  out.alpha0 = 2.0 / 3.0 * abc * CarlsonRD(b2, c2, a2);
  out.beta0 = 2.0 / 3.0 * abc * CarlsonRD(c2, a2, b2);
  out.gamma0 = 2.0 / 3.0 * abc * CarlsonRD(a2, b2, c2);
  return out;
}

Matrix6 SphereAddedMass(double radius, double density) {
  CheckPositive(radius, "sphere radius");
  CheckPositive(density, "density");
  Matrix6 m = Matrix6::Zero();
  const double a = 2.0 / 3.0 * kPi * density * radius * radius * radius;
  m(0, 0) = m(1, 1) = m(2, 2) = a;
  return m;
}

Matrix6 EllipsoidAddedMass(double a, double b, double c, double density) {
  CheckPositive(density, "density");
  const LambIntegrals k = ComputeLambIntegrals(a, b, c);
  const double mass = 4.0 / 3.0 * kPi * density * a * b * c;
  Matrix6 m = Matrix6::Zero();
  m(0, 0) = k.alpha0 / (2.0 - k.alpha0) * mass;
  m(1, 1) = k.beta0 / (2.0 - k.beta0) * mass;
  m(2, 2) = k.gamma0 / (2.0 - k.gamma0) * mass;
  m(3, 3) = RotationalTerm(mass, b, c, k.beta0, k.gamma0);
  m(4, 4) = RotationalTerm(mass, c, a, k.gamma0, k.alpha0);
  m(5, 5) = RotationalTerm(mass, a, b, k.alpha0, k.beta0);
  return m;
}

Matrix6 ProlateSpheroidAddedMass(double length, double diameter, double density) {
  CheckPositive(length, "spheroid length");
  CheckPositive(diameter, "spheroid diameter");
  if (length < diameter) throw std::invalid_argument("a prolate spheroid needs length >= diameter");
  return EllipsoidAddedMass(length / 2, diameter / 2, diameter / 2, density);
}

Matrix6 CylinderAddedMass(double length, double diameter, double density) {
  CheckPositive(length, "cylinder length");
  CheckPositive(diameter, "cylinder diameter");
  CheckPositive(density, "density");
  const double r = diameter / 2;
  const double per_length = density * kPi * r * r;  // 2-D cylinder, C_a = 1
  Matrix6 m = Matrix6::Zero();
  m(1, 1) = m(2, 2) = per_length * length;
  m(4, 4) = m(5, 5) = per_length * length * length * length / 12.0;
  // Axial: Lamb's k1 of the spheroid with the same length-to-diameter ratio, times the cylinder's
  // displaced mass (strip theory has no axial term).
  const double a = std::max(length, diameter) / 2;
  const double b = std::min(length, diameter) / 2;
  const LambIntegrals k = ComputeLambIntegrals(a, b, b);
  const double k1 = length >= diameter ? k.alpha0 / (2.0 - k.alpha0) : k.beta0 / (2.0 - k.beta0);
  m(0, 0) = k1 * per_length * length;
  return m;
}

Matrix6 TransportAddedMass(const Matrix6& M_P, const Vector3& p_OP) {
  // ν_P = H ν_O with H = [I S(r)ᵀ; 0 I] (v_P = v_O + ω × r); equal kinetic energy gives
  // M_O = Hᵀ M_P H (Fossen 2011 §3.3, the same transformation as for M_RB).
  Matrix6 H = Matrix6::Identity();
  H.block<3, 3>(0, 3) = Skew(p_OP).transpose();
  return H.transpose() * M_P * H;
}

}  // namespace avalon
