// Speed of the geometry subsystem's per-substep work: clipping a hull against the water plane.
// Issue 3's budget: a 2,000-triangle hull in at most 20 µs. Run from a Release build.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/mesh_hull.h"
#include "avalon/geometry/triangle_mesh.h"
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

BENCHMARK_MAIN();
