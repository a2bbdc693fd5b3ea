// Added mass of simple shapes from potential flow (Lamb 1932 §373; Imlay 1961, DTMB 1528;
// Newman 1977 §4.15), used to give a vehicle a default M_A from its geometry.
//
// Matrices are 6×6, positive, about the shape's centre, axes along the shape's axes (x the axis of
// revolution or the first semi-axis), SNAME order [u v w p q r].
#pragma once

#include "avalon/types.h"

namespace avalon {

/// Lamb's ellipsoid integrals α0, β0, γ0 for semi-axes a, b, c [m] (> 0).
struct LambIntegrals {
  double alpha0 = 0, beta0 = 0, gamma0 = 0;
};
LambIntegrals ComputeLambIntegrals(double a, double b, double c);

/// Sphere of radius r: ⅔πρr³ in each translation, nothing in rotation.
Matrix6 SphereAddedMass(double radius, double density);
/// Ellipsoid with semi-axes a, b, c along x, y, z (exact; Lamb/Imlay).
Matrix6 EllipsoidAddedMass(double a, double b, double c, double density);
/// Prolate spheroid of length L and diameter D (L ≥ D): the ellipsoid with b = c.
Matrix6 ProlateSpheroidAddedMass(double length, double diameter, double density);
/// Circular cylinder of length L and diameter D along x: strip theory for sway, heave, pitch and
/// yaw (ρπr² per metre, ρπr²L³/12); axial from the prolate spheroid of the same L/D scaled to the
/// cylinder's volume (an approximation; docs/references.md §5 gives the spheroid's k₁); none in
/// roll.
Matrix6 CylinderAddedMass(double length, double diameter, double density);

/// M_A about point O given it about point P, p_OP from O (Fossen 2011 §3.3): Hᵀ M H, H = [I
/// S(p_OP)ᵀ; 0 I].
Matrix6 TransportAddedMass(const Matrix6& M_P, const Vector3& p_OP);

}  // namespace avalon
