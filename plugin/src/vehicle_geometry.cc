#include "avalon/vehicle_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "avalon/error.h"
#include "avalon/frames.h"
#include "avalon/vehicle_model.h"
#include "internal/vehicle_file_internal.h"

namespace avalon {
namespace internal {
namespace {

// The mismatch allowed between the mesh and [hydrostatics]: 1 % of the displaced volume, and for
// the centre of buoyancy 1 % of the mesh's length (issue 12).
constexpr double kHydrostaticsTolerance = 0.01;

template <class... Args>
std::string Format(const char* format, Args... args) {
  char text[320];
  std::snprintf(text, sizeof text, format, args...);
  return text;
}

ConvexDecompositionSettings ReadDecomposition(const ConfigTable& t, ConvexDecompositionSettings d) {
  const std::int64_t clusters = t.GetInt("min_clusters", d.min_clusters);
  if (clusters < 1 || clusters > 100000) t.Fail("min_clusters", "must be in [1, 100000]");
  d.min_clusters = int(clusters);
  d.concavity = t.GetPositive("concavity", d.concavity);
  const std::int64_t vertices = t.GetInt("max_vertices_per_hull", d.max_vertices_per_hull);
  if (vertices < 4 || vertices > 100000) t.Fail("max_vertices_per_hull", "must be in [4, 100000]");
  d.max_vertices_per_hull = int(vertices);
  d.compacity_weight = t.GetNonNegative("compacity_weight", d.compacity_weight);
  d.volume_weight = t.GetNonNegative("volume_weight", d.volume_weight);
  d.connect_distance = t.GetNonNegative("connect_distance", d.connect_distance);
  d.add_extra_distance_points = t.GetBool("add_extra_distance_points", d.add_extra_distance_points);
  d.add_face_points = t.GetBool("add_face_points", d.add_face_points);
  t.CheckNoUnknownKeys();
  return d;
}

}  // namespace

std::optional<VehicleGeometry> ReadVehicleGeometry(const ConfigTable& root,
                                                   const VehicleModel& model) {
  const std::optional<ConfigTable> t = root.FindTable("geometry");
  if (!t) return std::nullopt;
  VehicleGeometry g;
  g.source = root.document().source();
  g.mesh.path = t->GetPath("mesh");
  g.line = t->LineOf("mesh");
  g.mesh.scale = t->GetPositive("scale", 1.0);
  g.mesh.axes = t->GetString("axes", "FLU");
  try {
    RotationFromBodyAxes(g.mesh.axes);
  } catch (const std::invalid_argument& e) {
    t->Fail("axes", e.what());
  }
  g.mesh.body_axes = "FRD";  // loaded into S
  g.origin_S = t->GetVector3("origin", Vector3::Zero());
  g.free_flooding_volume = t->GetNonNegative("free_flooding_volume", 0.0);
  if (t->Has("cache")) g.decomposition.cache_directory = t->GetPath("cache");
  if (const std::optional<ConfigTable> d = t->FindTable("decomposition")) {
    g.decomposition = ReadDecomposition(*d, g.decomposition);
  }
  t->CheckNoUnknownKeys();

  g.mesh_S = LoadMesh(g.mesh).mesh;
  TranslateMesh(&g.mesh_S, g.origin_S);
  g.solid = ComputeSolidProperties(g.mesh_S);
  g.mesh_B = g.mesh_S;
  TranslateMesh(&g.mesh_B, -model.mass.center_of_gravity);
  RotateMesh(&g.mesh_B, model.R_BS);

  // The mesh against [hydrostatics] (issue 12): volume, then centre of buoyancy.
  if (!(g.free_flooding_volume < g.solid.volume)) {
    t->Fail("free_flooding_volume",
            Format("must be below the mesh's volume, %.4g m^3", g.solid.volume));
  }
  const ConfigTable hydrostatics = root.GetTable("hydrostatics");
  const double displaced = model.hydrostatics.displaced_volume;
  const double mesh_displaced = g.solid.volume - g.free_flooding_volume;
  if (std::abs(mesh_displaced - displaced) > kHydrostaticsTolerance * displaced) {
    hydrostatics.Fail(
        "displaced_volume",
        Format("%.6g m^3, but the [geometry] mesh gives %.6g m^3 (its volume less "
               "free_flooding_volume): %.2f %% apart, more than 1 %%",
               displaced, mesh_displaced, 100 * std::abs(mesh_displaced - displaced) / displaced));
  }
  const double length = (g.mesh_S.BoundsMax() - g.mesh_S.BoundsMin()).maxCoeff();
  const Vector3 cb = model.hydrostatics.center_of_buoyancy;
  const double shift = (g.solid.centroid - cb).norm();
  if (shift > kHydrostaticsTolerance * length) {
    const std::string key =
        hydrostatics.Has("center_of_buoyancy") ? "center_of_buoyancy" : "displaced_volume";
    hydrostatics.Fail(key, Format("the [geometry] mesh's centroid is at [%.4f, %.4f, %.4f] m, "
                                  "%.4f m from the centre of buoyancy: more than 1 %% of the "
                                  "mesh's length (%.3f m)",
                                  g.solid.centroid.x(), g.solid.centroid.y(), g.solid.centroid.z(),
                                  shift, length));
  }
  return g;
}

}  // namespace internal

OwnedShape MakeVehicleCollisionShape(const VehicleGeometry& geometry,
                                     const ConvexHullSettings& hull_settings) {
  return MakeCompoundShape(DecomposeConvex(geometry.mesh_B, geometry.decomposition), hull_settings);
}

}  // namespace avalon
