// The scenery of the thesis's simulation window: the seabed ("seabottom.off"), the reference
// water tower ("reference.off") and the underwater light ("underwater_light.off").
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "assets.h"
#include "shapes.h"

namespace avalon {
namespace {

// Seabed (assumptions): 400 m x 400 m, 5 m cells, a closed block 20 m deep under the relief.
constexpr double kSeabedSize = 400.0;
constexpr int kSeabedCells = 80;
constexpr double kSeabedBottomZ = -20.0;
constexpr std::uint64_t kSeabedSeed = 1993;  // The thesis's year; any fixed seed will do.
// Relief octaves: wavelength [m] and amplitude [m]; the sum stays within +-3.75 m.
constexpr double kOctaveWavelength[] = {100.0, 50.0, 25.0, 12.5};
constexpr double kOctaveAmplitude[] = {2.0, 1.0, 0.5, 0.25};

// Sloping seabed (issue 12's 10 degree case): a plane rising 10 degrees toward +y, 200 m square,
// 5 m cells; the block's underside 20 m below its lowest point.
constexpr double kPi = 3.14159265358979323846;
constexpr double kSlopeDeg = 10.0;
constexpr double kSlopeSize = 200.0;
constexpr int kSlopeCells = 40;
constexpr double kSlopeBottomZ = -37.6327;  // -100 tan 10 deg - 20, rounded down

// Tower (assumptions): 30 m tall, a 10 m tank on a 2 m column, on a 6 m plinth.
const std::vector<ProfilePoint> kTowerProfile = {{0.0, 0.0},  {0.0, 3.0},  {1.0, 3.0},
                                                 {1.0, 1.0},  {20.0, 1.0}, {22.0, 5.0},
                                                 {28.0, 5.0}, {30.0, 0.0}};
constexpr double kTowerHeight = 30.0;
constexpr double kTowerTankRadius = 5.0;

// Light (assumptions): a lamp on a 2 m post, lens facing up at 2.4 m.
const std::vector<ProfilePoint> kLightProfile = {{0.0, 0.0},   {0.0, 0.5},  {0.15, 0.5},
                                                 {0.15, 0.06}, {2.0, 0.06}, {2.0, 0.15},
                                                 {2.35, 0.28}, {2.4, 0.28}, {2.4, 0.0}};
constexpr double kLightHeight = 2.4;
constexpr double kLightLensRadius = 0.28;
constexpr double kLightBaseRadius = 0.5;

// SplitMix64 (Steele, Lea & Flood 2014): a fixed, portable hash, so the relief is the same on
// every platform (std:: distributions are not).
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Lattice value in [-1, 1] for integer point (i, j) of an octave.
double LatticeValue(long long i, long long j, int octave) {
  std::uint64_t h = SplitMix64(kSeabedSeed);
  h = SplitMix64(h ^ static_cast<std::uint64_t>(octave));
  h = SplitMix64(h ^ static_cast<std::uint64_t>(i));
  h = SplitMix64(h ^ static_cast<std::uint64_t>(j));
  return static_cast<double>(h >> 11) / static_cast<double>(1ull << 53) * 2.0 - 1.0;
}

// Value noise: lattice values blended with the smoothstep 3t^2 - 2t^3.
double Relief(double x, double y) {
  double z = 0.0;
  for (int o = 0; o < 4; ++o) {
    const double u = x / kOctaveWavelength[o], v = y / kOctaveWavelength[o];
    const double fu = std::floor(u), fv = std::floor(v);
    const long long i = static_cast<long long>(fu), j = static_cast<long long>(fv);
    double su = u - fu, sv = v - fv;
    su = su * su * (3.0 - 2.0 * su);
    sv = sv * sv * (3.0 - 2.0 * sv);
    const double a = LatticeValue(i, j, o), b = LatticeValue(i + 1, j, o);
    const double c = LatticeValue(i, j + 1, o), d = LatticeValue(i + 1, j + 1, o);
    z += kOctaveAmplitude[o] * ((a * (1 - su) + b * su) * (1 - sv) + (c * (1 - su) + d * su) * sv);
  }
  return z;
}

}  // namespace

namespace {

// A closed terrain block: the top surface z = height(x, y) on a square grid centred at the origin
// (row-major with x fastest, so a heightfield can be read straight off the first (cells + 1)^2
// vertices), vertical sides, and a flat underside at bottom_z.
template <class Height>
AssetMesh BuildTerrainBlock(double size, int cells, double bottom_z, const Height& height) {
  AssetMesh mesh;
  const int n = cells;
  const double cell = size / n, half = 0.5 * size;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = -half + cell * i, y = -half + cell * j;
      mesh.AddVertex(Eigen::Vector3d(x, y, height(x, y)));
    }
  }
  auto top = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.AddQuad(top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1));
    }
  }
  // The boundary of the top grid, counter-clockwise seen from above, and the bottom ring under it.
  std::vector<int> rim;
  for (int i = 0; i < n; ++i) rim.push_back(top(i, 0));
  for (int j = 0; j < n; ++j) rim.push_back(top(n, j));
  for (int i = n; i > 0; --i) rim.push_back(top(i, n));
  for (int j = n; j > 0; --j) rim.push_back(top(0, j));
  std::vector<int> bottom;
  for (int v : rim) {
    const Eigen::Vector3d p = mesh.vertices[v];
    bottom.push_back(mesh.AddVertex(Eigen::Vector3d(p.x(), p.y(), bottom_z)));
  }
  const int m = static_cast<int>(rim.size());
  for (int k = 0; k < m; ++k) {
    const int kn = (k + 1) % m;
    mesh.AddQuad(rim[kn], rim[k], bottom[k], bottom[kn]);
  }
  const int centre = mesh.AddVertex(Eigen::Vector3d(0.0, 0.0, bottom_z));
  for (int k = 0; k < m; ++k) mesh.AddTriangle(centre, bottom[(k + 1) % m], bottom[k]);
  OrientOutward(mesh, 0);
  return mesh;
}

}  // namespace

AssetMesh BuildSeabed() {
  return BuildTerrainBlock(kSeabedSize, kSeabedCells, kSeabedBottomZ, Relief);
}

AssetMesh BuildSlopedSeabed() {
  const double rise = std::tan(kSlopeDeg * kPi / 180.0);
  return BuildTerrainBlock(kSlopeSize, kSlopeCells, kSlopeBottomZ,
                           [rise](double, double y) { return rise * y; });
}

AssetMesh BuildTower() {
  AssetMesh mesh;
  AddSolidOfRevolution(mesh, kTowerProfile, 32, FrameAlongZ());
  OrientOutward(mesh, 0);
  return mesh;
}

AssetMesh BuildLight() {
  AssetMesh mesh;
  AddSolidOfRevolution(mesh, kLightProfile, 24, FrameAlongZ());
  OrientOutward(mesh, 0);
  return mesh;
}

std::string SceneryFeatures() {
  const double cell = kSeabedSize / kSeabedCells;
  std::string t;
  t +=
      "# ---------------------------------------------------------------------------------------\n";
  t += "# Seabed (seabed.off): a closed block, centred at the origin, z up. Its first\n";
  t += "# (cells + 1)^2 vertices are the top surface, row-major with x fastest, from (-half, "
       "-half).\n";
  t += "[seabed]\n";
  t += "size = " + Num(kSeabedSize) + "  # square side [m]\n";
  t += "cells = " + std::to_string(kSeabedCells) + "  # per side\n";
  t += "cell_size = " + Num(cell) + "  # [m]\n";
  double low = 0.0, high = 0.0;
  for (int j = 0; j <= kSeabedCells; ++j) {
    for (int i = 0; i <= kSeabedCells; ++i) {
      const double z = Relief(-0.5 * kSeabedSize + cell * i, -0.5 * kSeabedSize + cell * j);
      low = std::min(low, z);
      high = std::max(high, z);
    }
  }
  t += "relief_bound = " + Num(3.75) + "  # |z| of the top surface can never exceed this [m]\n";
  t += "relief_min = " + Num(low) + "  # lowest top-surface vertex [m]\n";
  t += "relief_max = " + Num(high) + "  # highest top-surface vertex [m]\n";
  t += "bottom_z = " + Num(kSeabedBottomZ) + "  # flat underside of the block [m]\n";
  t += "seed = " + std::to_string(kSeabedSeed) + "\n\n";
  t += "# Sloping seabed (seabed_slope_10deg.off): a closed block, centred at the origin, z up,\n";
  t += "# its top the plane z = tan(slope) y (rising toward +y). Vertex layout as seabed.off.\n";
  t += "[seabed_slope]\n";
  t += "slope_deg = " + Num(kSlopeDeg) + "  # [deg]\n";
  t += "size = " + Num(kSlopeSize) + "  # square side [m]\n";
  t += "cells = " + std::to_string(kSlopeCells) + "  # per side\n";
  t += "bottom_z = " + Num(kSlopeBottomZ) + "  # flat underside of the block [m]\n\n";
  t += "# Reference water tower (tower.off): body of revolution about z, base at z = 0.\n";
  t += "[tower]\n";
  t += "height = " + Num(kTowerHeight) + "  # [m]\n";
  t += "tank_radius = " + Num(kTowerTankRadius) + "  # [m]\n";
  t += "base_centre = " + Vec(0.0, 0.0, 0.0) + "  # [m]\n\n";
  t += "# Underwater light (light.off): body of revolution about z, base at z = 0.\n";
  t += "[light]\n";
  t += "height = " + Num(kLightHeight) + "  # [m]\n";
  t += "base_radius = " + Num(kLightBaseRadius) + "  # [m]\n";
  t += "lens_centre = " + Vec(0.0, 0.0, kLightHeight) + "  # where the light comes from [m]\n";
  t += "lens_radius = " + Num(kLightLensRadius) + "  # [m]\n";
  t += "axis = " + Vec(0.0, 0.0, 1.0) + "  # the beam points up\n";
  return t;
}

}  // namespace avalon
