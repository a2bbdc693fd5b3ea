// The generated assets: the DSRV, the Los Angeles-class-like submarine, the seabed, the reference
// water tower and the underwater light, plus features.toml. Every dimension and its source is in
// docs/assets.md.
#ifndef AVALON_TOOLS_MAKE_ASSETS_ASSETS_H_
#define AVALON_TOOLS_MAKE_ASSETS_ASSETS_H_

#include <string>
#include <vector>

#include "asset_mesh.h"

namespace avalon {

/// Tessellation of one mesh: a physics (low-poly) or a render (finer) version.
struct Detail {
  int segments = 24;         ///< Vertices around a body of revolution; a multiple of 24.
  double max_spacing = 1.0;  ///< Largest gap between hull stations along the axis [m].
  int arc_steps = 6;         ///< Steps over a quarter circle (bow ellipse, sail nose).
};

AssetMesh BuildDsrv(const Detail& detail);
AssetMesh BuildSubmarine(const Detail& detail);
AssetMesh BuildSeabed();
AssetMesh BuildSlopedSeabed();
AssetMesh BuildTower();
AssetMesh BuildLight();

/// The bounds the DSRV and submarine meshes must have (features.toml states them too) [m].
Bounds DsrvBounds();
Bounds SubmarineBounds();

/// The [dsrv], [submarine] and scenery tables of features.toml.
std::string DsrvFeatures();
std::string SubmarineFeatures();
std::string SceneryFeatures();

/// One generated file: its name in assets/meshes/ and its full text.
struct GeneratedFile {
  std::string name;
  std::string text;
  bool is_mesh = false;
};

/// Builds every asset, checks each mesh (CheckClosedMesh, triangle budget, expected bounds) and
/// returns the files. Throws std::runtime_error naming the mesh and the problems if a check fails.
std::vector<GeneratedFile> GenerateAssets();

/// Formats a number for features.toml (fixed, 4 decimals).
std::string Num(double value);
/// Formats a 3-vector for features.toml: "[x, y, z]".
std::string Vec(double x, double y, double z);

}  // namespace avalon

#endif  // AVALON_TOOLS_MAKE_ASSETS_ASSETS_H_
