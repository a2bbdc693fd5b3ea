// Speed of the geometry subsystem's per-substep work: clipping a hull against the water plane
// (issue 3's budget: a 2,000-triangle hull in at most 20 µs); and the one-off work of a vehicle
// file's [geometry]: loading it, and its HACD collision shape uncached and cached (issue 12).
// Run from a Release build.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/mesh_hull.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/vehicle.h"
#include "geometry/mesh_factory.h"

namespace {

// A UV sphere of 32 bands × 32 segments: 1,984 triangles, 994 vertices.
const avalon::MeshHull& Hull2000() {
  static const avalon::MeshHull hull(avalon::testing::MakeUvSphere(1.2, 32, 32));
  return hull;
}

// Half submerged at a tilt that changes every iteration, so no triangle is trivially skipped
// by the same branch each time.
void BM_ClipHullHalfSubmerged(benchmark::State& state) {
  const avalon::MeshHull& hull = Hull2000();
  double angle = 0;
  for (auto _ : state) {
    angle += 0.001;
    const avalon::Vector3 down(std::sin(angle), 0.3 * std::cos(angle), -1.0);
    const auto result = hull.SubmergedBelowPlane(down.normalized(), 0.1 * std::sin(3 * angle));
    benchmark::DoNotOptimize(result);
  }
  state.counters["triangles"] = hull.triangle_count();
}
BENCHMARK(BM_ClipHullHalfSubmerged)->Unit(benchmark::kMicrosecond);

// Fully submerged: the bounding-sphere fast path.
void BM_ClipHullFullySubmerged(benchmark::State& state) {
  const avalon::MeshHull& hull = Hull2000();
  for (auto _ : state) {
    const auto result = hull.SubmergedBelowPlane(avalon::Vector3(0, 0, -1), 10.0);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_ClipHullFullySubmerged)->Unit(benchmark::kMicrosecond);

// The committed DSRV physics hull (1,856 triangles), surfaced to its axis.
void BM_ClipDsrvHullAtTheSurface(benchmark::State& state) {
  static const avalon::MeshHull hull = [] {
    avalon::TriangleMesh mesh =
        avalon::LoadMesh({std::string(AVALON_ASSETS_DIR) + "/meshes/dsrv_hull.off"}).mesh;
    avalon::TranslateMesh(&mesh, -avalon::ComputeSolidProperties(mesh).centroid);
    return avalon::MeshHull(mesh);
  }();
  double angle = 0;
  for (auto _ : state) {
    angle += 0.001;
    const avalon::Vector3 down(0.05 * std::sin(angle), 0.1 * std::cos(angle), -1.0);
    benchmark::DoNotOptimize(hull.SubmergedBelowPlane(down.normalized(), 0.0));
  }
  state.counters["triangles"] = hull.triangle_count();
}
BENCHMARK(BM_ClipDsrvHullAtTheSurface)->Unit(benchmark::kMicrosecond);

}  // namespace

// The DSRV's collision shape from its vehicle file's [geometry] (MakeVehicleCollisionShape): the
// first run, HACD with an empty cache (the README's figure), and every later one, read from the
// cache. Wall time: HACD is single-threaded.
void BM_VehicleCollisionShapeUncached(benchmark::State& state) {
  avalon::Vehicle dsrv =
      avalon::LoadVehicle(std::string(AVALON_ASSETS_DIR) + "/vehicles/dsrv.toml");
  avalon::VehicleGeometry& g = *dsrv.geometry;
  g.decomposition.cache_directory =
      std::filesystem::temp_directory_path() / "avalon_bm_hacd_uncached";
  int pieces = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(g.decomposition.cache_directory);
    state.ResumeTiming();
    const avalon::OwnedShape shape = avalon::MakeVehicleCollisionShape(g);
    pieces = shape.part_count();
  }
  state.counters["pieces"] = pieces;
  std::filesystem::remove_all(g.decomposition.cache_directory);
}
BENCHMARK(BM_VehicleCollisionShapeUncached)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_VehicleCollisionShapeCached(benchmark::State& state) {
  avalon::Vehicle dsrv =
      avalon::LoadVehicle(std::string(AVALON_ASSETS_DIR) + "/vehicles/dsrv.toml");
  avalon::VehicleGeometry& g = *dsrv.geometry;
  g.decomposition.cache_directory =
      std::filesystem::temp_directory_path() / "avalon_bm_hacd_cached";
  avalon::MakeVehicleCollisionShape(g);  // fills the cache
  for (auto _ : state) benchmark::DoNotOptimize(avalon::MakeVehicleCollisionShape(g).part_count());
}
BENCHMARK(BM_VehicleCollisionShapeCached)->Unit(benchmark::kMillisecond)->UseRealTime();

// Loading the vehicle file with its [geometry] (mesh read, validated, checked; no HACD).
void BM_LoadVehicleWithGeometry(benchmark::State& state) {
  const std::string path = std::string(AVALON_ASSETS_DIR) + "/vehicles/dsrv.toml";
  for (auto _ : state) benchmark::DoNotOptimize(avalon::LoadVehicle(path).geometry->solid.volume);
}
BENCHMARK(BM_LoadVehicleWithGeometry)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
