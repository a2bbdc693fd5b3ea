// Properties from geometry: volume and centre of buoyancy, the inertia of a solid and of a thin
// shell with point payloads, the equivalent ellipsoid that gives default added mass, and the
// cross-flow stations of the thesis's strip drag.
//
// Everything is in the mesh's own frame and units (metres; the frame the mesh was loaded into,
// triangle_mesh.h). Inertia tensors are about the stated centre, in the mesh's axes [kg·m^2].
#pragma once

#include <vector>

#include "avalon/geometry/triangle_mesh.h"
#include "avalon/types.h"
#include "avalon/vehicle_model.h"

namespace avalon {

/// Mass, centre and inertia of a rigid body or of one part of it.
struct RigidMass {
  double mass = 0;                    ///< [kg], >= 0
  Vector3 center = Vector3::Zero();   ///< centre of mass [m], mesh frame
  Matrix3 inertia = Matrix3::Zero();  ///< about `center`, mesh axes [kg·m^2]
};

/// Volume properties of a closed mesh: exact for the polyhedron (signed tetrahedra from the
/// origin; Eberly 2002, "Polyhedral Mass Properties (Revisited)", after Mirtich 1996).
struct SolidProperties {
  double volume = 0;                   ///< [m^3], > 0 for a valid mesh
  Vector3 centroid = Vector3::Zero();  ///< centre of volume = the CB when fully submerged [m]
  /// Second moments of volume about the centroid, C = ∫ (r - c)(r - c)ᵀ dV [m^5].
  Matrix3 second_moment = Matrix3::Zero();

  /// The uniform solid of this density [kg/m^3]: mass ρV, centre the centroid, inertia
  /// ρ (tr(C) I - C) about it.
  RigidMass Solid(double density) const;
};

/// Exact volume, centroid and second moments of a closed, outward-oriented mesh.
SolidProperties ComputeSolidProperties(const TriangleMesh& mesh);

/// Surface properties: the mesh as a thin shell of uniform areal density.
struct ShellProperties {
  double area = 0;                     ///< [m^2]
  Vector3 centroid = Vector3::Zero();  ///< centre of area [m]
  /// Second moments of area about the centroid, ∫ (r - c)(r - c)ᵀ dA [m^4] (exact per triangle).
  Matrix3 second_moment = Matrix3::Zero();

  /// The shell of this areal density [kg/m^2] (thin-wall approximation: wall thickness small
  /// against the radii of curvature).
  RigidMass Shell(double areal_density) const;
  /// The shell whose total mass is `mass` [kg].
  RigidMass ShellOfMass(double mass) const;
};

ShellProperties ComputeShellProperties(const TriangleMesh& mesh);

/// A point mass (payload, ballast, machinery lumped at a point) [kg] at `position` [m].
RigidMass PointMassAt(double mass, const Vector3& position);

/// Combines parts into one body: total mass, mass-weighted centre, inertias moved to that centre by
/// the parallel-axis theorem. Throws std::invalid_argument if the total mass is not positive.
RigidMass CombineMasses(const std::vector<RigidMass>& parts);

/// The ellipsoid with the solid's second moments (shape and axes) scaled to the solid's volume:
/// semi-axes a_i ∝ √(5 λ_i), λ_i the eigenvalues of C / V (for a solid ellipsoid C / V has
/// eigenvalues a_i² / 5, so an ellipsoid mesh is reproduced exactly).
struct EquivalentEllipsoid {
  Vector3 semi_axes = Vector3::Zero();  ///< a, b, c [m], along the columns of `axes`
  Matrix3 axes = Matrix3::Identity();   ///< principal directions in the mesh frame (rotation)
  Vector3 center = Vector3::Zero();     ///< the solid's centroid [m], mesh frame
};

/// Principal axes are ordered to stay as close as possible to the mesh's x, y, z (so an elongated
/// hull along x gets `a` along x) and form a right-handed rotation.
EquivalentEllipsoid ComputeEquivalentEllipsoid(const SolidProperties& solid);

/// Added mass of the equivalent ellipsoid [kg, kg·m, kg·m^2] about its centre, in the mesh's axes,
/// ordered [linear; angular] (Lamb 1932 §373 through EllipsoidAddedMass). To use it in a
/// VehicleModel, rotate it into S with RotateSixByAxes(M, R_SB) and set the reference point to the
/// ellipsoid centre expressed from O in S.
Matrix6 EllipsoidAddedMassOf(const EquivalentEllipsoid& ellipsoid, double density);

/// Expresses a 6×6 matrix given in frame A's axes in frame B's axes: blockdiag(R_BA, R_BA) M
/// blockdiag(R_BA, R_BA)ᵀ (R_BA a proper rotation).
Matrix6 RotateSixByAxes(const Matrix6& M_A, const Matrix3& R_BA);

/// Cross-flow stations: the hull sliced across its x axis at `count` (>= 2) equally spaced
/// stations from the aftmost to the foremost point. Breadth is the hull's extent along y there,
/// height its extent along z (the mesh must have x along the hull; with Avalon's FLU meshes y and z
/// extents are breadth and height whatever their sign). `x` is from the mesh origin along the mesh
/// x axis; shift it by O's position for a VehicleModel. Throws std::invalid_argument for count < 2
/// or an empty mesh.
std::vector<CrossFlowStation> ComputeCrossFlowStations(const TriangleMesh& mesh, int count);

}  // namespace avalon
