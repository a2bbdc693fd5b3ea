#include "avalon/geometry/collision_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <HACD/hacdHACD.h>

#include "avalon/error.h"
#include "avalon/frames.h"

namespace avalon {

// Fills OwnedShape's private parts; the factories below are its only users.
struct OwnedShapeBuilder {
  static std::vector<btScalar>& scalars(OwnedShape& s) { return s.scalars_; }
  static std::vector<int>& indices(OwnedShape& s) { return s.indices_; }
  static std::unique_ptr<btStridingMeshInterface>& mesh_interface(OwnedShape& s) {
    return s.mesh_interface_;
  }
  static std::vector<std::unique_ptr<btCollisionShape>>& children(OwnedShape& s) {
    return s.children_;
  }
  static void SetRoot(OwnedShape& s, std::unique_ptr<btCollisionShape> root, int parts) {
    s.root_ = root.get();
    s.owned_root_ = std::move(root);
    s.part_count_ = parts;
  }
  static void SetInner(OwnedShape& s, OwnedShape inner) {
    s.inner_ = std::make_unique<OwnedShape>(std::move(inner));
  }
  static const OwnedShape& inner(const OwnedShape& s) { return *s.inner_; }
};

OwnedShape::OwnedShape() = default;
OwnedShape::~OwnedShape() = default;
OwnedShape::OwnedShape(OwnedShape&& other) noexcept { *this = std::move(other); }

OwnedShape& OwnedShape::operator=(OwnedShape&& other) noexcept {
  if (this != &other) {
    // Release our shapes before what they point into, then take the other's; leave it empty.
    root_ = nullptr;
    owned_root_ = std::move(other.owned_root_);
    inner_ = std::move(other.inner_);
    children_ = std::move(other.children_);
    mesh_interface_ = std::move(other.mesh_interface_);
    indices_ = std::move(other.indices_);
    scalars_ = std::move(other.scalars_);
    root_ = other.root_;
    part_count_ = other.part_count_;
    other.root_ = nullptr;
    other.part_count_ = 0;
  }
  return *this;
}

namespace {

using Builder = OwnedShapeBuilder;

// Cache entries carry this version; bump it when the format or the decomposition code changes.
constexpr int kCacheFormatVersion = 1;

void CheckHullSettings(const ConvexHullSettings& settings) {
  if (!(settings.margin >= 0) || settings.max_points < 4) {
    throw std::invalid_argument("ConvexHullSettings: margin must be >= 0 and max_points >= 4");
  }
}

// A btConvexHullShape of the points: interior points dropped (btConvexHullComputer), reduced with
// btShapeHull when it still has more than max_points, polyhedral features for stable contacts.
std::unique_ptr<btConvexHullShape> HullOfPoints(const std::vector<Vector3>& points,
                                                const ConvexHullSettings& settings) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vector3& p : points) hull->addPoint(ToBullet(p), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  if (hull->getNumPoints() > settings.max_points) {
    btShapeHull reducer(hull.get());
    reducer.buildHull(hull->getMargin(), 0);
    auto reduced = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < reducer.numVertices(); ++i) {
      reduced->addPoint(reducer.getVertexPointer()[i], false);
    }
    reduced->recalcLocalAabb();
    reduced->optimizeConvexHull();
    hull = std::move(reduced);
  }
  hull->setMargin(btScalar(settings.margin));
  hull->recalcLocalAabb();  // the cached AABB includes the margin
  hull->initializePolyhedralFeatures();
  return hull;
}

// FNV-1a, 64 bit.
class Fnv1a {
 public:
  void Add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 1099511628211ULL;
    }
  }
  template <class T>
  void AddValue(const T& value) {
    Add(&value, sizeof value);
  }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

std::string HexKey(std::uint64_t key) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key));
  return text;
}

std::filesystem::path CachePath(const ConvexDecompositionSettings& settings, std::uint64_t key) {
  return settings.cache_directory / ("hacd-" + HexKey(key) + ".txt");
}

// Reads a cache entry; false if it is missing, of another version or key, or damaged in any way.
bool ReadCache(const std::filesystem::path& path, std::uint64_t key,
               std::vector<std::vector<Vector3>>* pieces) {
  std::ifstream in(path);
  if (!in) return false;
  std::string magic, key_word, key_text, pieces_word, end_word;
  int version = 0;
  long count = 0;
  if (!(in >> magic >> version >> key_word >> key_text >> pieces_word >> count)) return false;
  if (magic != "avalon-hacd" || version != kCacheFormatVersion || key_word != "key" ||
      key_text != HexKey(key) || pieces_word != "pieces" || count <= 0 || count > 100000) {
    return false;
  }
  pieces->assign(std::size_t(count), {});
  for (auto& piece : *pieces) {
    std::string piece_word;
    long points = 0;
    if (!(in >> piece_word >> points) || piece_word != "piece" || points < 4 || points > 100000) {
      return false;
    }
    piece.resize(std::size_t(points));
    for (Vector3& p : piece) {
      if (!(in >> p.x() >> p.y() >> p.z()) || !p.allFinite()) return false;
    }
  }
  return bool(in >> end_word) && end_word == "end";
}

// Writes a cache entry through a temporary file and a rename, so a reader never sees half of one.
void WriteCache(const std::filesystem::path& path, std::uint64_t key,
                const std::vector<std::vector<Vector3>>& pieces) {
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) return;  // an unwritable cache only costs the recomputation next time
    char line[128];
    out << "avalon-hacd " << kCacheFormatVersion << "\nkey " << HexKey(key) << "\npieces "
        << pieces.size() << "\n";
    for (const auto& piece : pieces) {
      out << "piece " << piece.size() << "\n";
      for (const Vector3& p : piece) {
        std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
        out << line;
      }
    }
    out << "end\n";
    if (!out) return;
  }
  std::filesystem::rename(temporary, path, error);
  if (error) std::filesystem::remove(temporary, error);
}

std::vector<std::vector<Vector3>> RunHacd(const TriangleMesh& mesh,
                                          const ConvexDecompositionSettings& settings) {
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.vertices.size());
  for (const Vector3& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);

  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetNClusters(std::size_t(settings.min_clusters));
  hacd.SetConcavity(settings.concavity);
  hacd.SetNVerticesPerCH(std::size_t(settings.max_vertices_per_hull));
  hacd.SetCompacityWeight(settings.compacity_weight);
  hacd.SetVolumeWeight(settings.volume_weight);
  hacd.SetConnectDist(settings.connect_distance);
  hacd.SetAddExtraDistPoints(settings.add_extra_distance_points);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(settings.add_face_points);
  hacd.SetCallBack(nullptr);
  if (!hacd.Compute()) throw std::runtime_error("HACD failed to decompose the mesh");

  std::vector<std::vector<Vector3>> pieces;
  for (std::size_t c = 0; c < hacd.GetNClusters(); ++c) {
    const std::size_t n_points = hacd.GetNPointsCH(c);
    const std::size_t n_triangles = hacd.GetNTrianglesCH(c);
    if (n_points < 4) continue;  // a flat or empty cluster has no volume to collide with
    std::vector<HACD::Vec3<HACD::Real>> hull_points(n_points);
    std::vector<HACD::Vec3<long>> hull_triangles(n_triangles);
    hacd.GetCH(c, hull_points.data(), hull_triangles.data());
    std::vector<Vector3> piece;
    piece.reserve(n_points);
    for (const auto& p : hull_points) piece.emplace_back(p.X(), p.Y(), p.Z());
    pieces.push_back(std::move(piece));
  }
  if (pieces.empty()) throw std::runtime_error("HACD returned no convex piece with volume");
  return pieces;
}

}  // namespace

OwnedShape MakeConvexHullShape(const TriangleMesh& mesh, const ConvexHullSettings& settings) {
  CheckHullSettings(settings);
  if (mesh.vertices.size() < 4) {
    throw std::invalid_argument("MakeConvexHullShape: a hull needs at least four points");
  }
  OwnedShape owned;
  Builder::SetRoot(owned, HullOfPoints(mesh.vertices, settings), 1);
  return owned;
}

std::uint64_t ConvexDecompositionKey(const TriangleMesh& mesh,
                                     const ConvexDecompositionSettings& settings) {
  Fnv1a fnv;
  fnv.AddValue(kCacheFormatVersion);
  fnv.AddValue(std::uint64_t(mesh.vertices.size()));
  for (const Vector3& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) fnv.AddValue(v[k] == 0 ? 0.0 : v[k]);  // -0 hashes as +0
  }
  fnv.AddValue(std::uint64_t(mesh.triangles.size()));
  for (const auto& t : mesh.triangles)
    for (int v : t) fnv.AddValue(std::int32_t(v));
  fnv.AddValue(std::int32_t(settings.min_clusters));
  fnv.AddValue(settings.concavity);
  fnv.AddValue(std::int32_t(settings.max_vertices_per_hull));
  fnv.AddValue(settings.compacity_weight);
  fnv.AddValue(settings.volume_weight);
  fnv.AddValue(settings.connect_distance);
  fnv.AddValue(std::uint8_t(settings.add_extra_distance_points));
  fnv.AddValue(std::uint8_t(settings.add_face_points));
  return fnv.hash();
}

ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh,
                                    const ConvexDecompositionSettings& settings) {
  if (settings.min_clusters < 1 || !(settings.concavity > 0) ||
      settings.max_vertices_per_hull < 4 || !(settings.compacity_weight >= 0) ||
      !(settings.volume_weight >= 0) || !(settings.connect_distance >= 0)) {
    throw std::invalid_argument(
        "ConvexDecompositionSettings: need min_clusters >= 1, concavity > 0, "
        "max_vertices_per_hull >= 4 and non-negative weights and distance");
  }
  if (mesh.vertices.size() < 4 || mesh.triangles.size() < 4) {
    throw std::invalid_argument("DecomposeConvex: the mesh is too small to decompose");
  }
  ConvexDecomposition out;
  out.key = ConvexDecompositionKey(mesh, settings);
  const bool cached = !settings.cache_directory.empty();
  if (cached && ReadCache(CachePath(settings, out.key), out.key, &out.pieces)) {
    out.from_cache = true;
    return out;
  }
  out.pieces = RunHacd(mesh, settings);
  if (cached) WriteCache(CachePath(settings, out.key), out.key, out.pieces);
  return out;
}

OwnedShape MakeCompoundShape(const ConvexDecomposition& decomposition,
                             const ConvexHullSettings& settings) {
  CheckHullSettings(settings);
  if (decomposition.pieces.empty()) {
    throw std::invalid_argument("MakeCompoundShape: the decomposition has no pieces");
  }
  OwnedShape owned;
  auto compound = std::make_unique<btCompoundShape>(true, int(decomposition.pieces.size()));
  btTransform identity;
  identity.setIdentity();
  for (const auto& piece : decomposition.pieces) {
    auto hull = HullOfPoints(piece, settings);
    compound->addChildShape(identity, hull.get());
    Builder::children(owned).push_back(std::move(hull));
  }
  const int parts = compound->getNumChildShapes();
  Builder::SetRoot(owned, std::move(compound), parts);
  return owned;
}

OwnedShape MakeTriangleMeshShape(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) throw std::invalid_argument("MakeTriangleMeshShape: empty mesh");
  OwnedShape owned;
  auto& scalars = Builder::scalars(owned);
  auto& indices = Builder::indices(owned);
  scalars.reserve(3 * mesh.vertices.size());
  for (const Vector3& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) scalars.push_back(btScalar(v[k]));
  indices.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int v : t) indices.push_back(v);
  auto array = std::make_unique<btTriangleIndexVertexArray>(
      int(mesh.triangles.size()), indices.data(), int(3 * sizeof(int)), int(mesh.vertices.size()),
      scalars.data(), int(3 * sizeof(btScalar)));
  auto shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), true, true);
  Builder::mesh_interface(owned) = std::move(array);
  Builder::SetRoot(owned, std::move(shape), 1);
  return owned;
}

HeightGrid SampleHeightGrid(const TriangleMesh& terrain, double spacing, std::string_view source) {
  if (!(spacing > 0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("SampleHeightGrid: spacing must be > 0");
  }
  if (terrain.triangles.empty()) throw ConfigError(std::string(source), 0, "", "terrain is empty");
  const Vector3 low = terrain.BoundsMin(), high = terrain.BoundsMax();
  HeightGrid grid;
  grid.columns = int(std::floor((high.x() - low.x()) / spacing * (1 + 1e-12))) + 1;
  grid.rows = int(std::floor((high.y() - low.y()) / spacing * (1 + 1e-12))) + 1;
  if (grid.columns < 2 || grid.rows < 2) {
    throw ConfigError(std::string(source), 0, "spacing",
                      "terrain is smaller than two grid spacings across");
  }
  if (double(grid.columns) * grid.rows > 5e7) {
    throw ConfigError(std::string(source), 0, "spacing", "grid spacing gives over 5e7 points");
  }
  grid.spacing_x = grid.spacing_y = spacing;
  grid.origin = Vector3(low.x(), low.y(), 0);
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  grid.heights.assign(std::size_t(grid.columns) * grid.rows, kNone);
  // Each triangle writes the grid points inside its x-y projection (barycentric coordinates, with
  // a small tolerance so points on shared edges are not missed); the highest surface wins.
  constexpr double kEdgeTolerance = 1e-9;
  for (const auto& t : terrain.triangles) {
    const Vector3& a = terrain.vertices[t[0]];
    const Vector3& b = terrain.vertices[t[1]];
    const Vector3& c = terrain.vertices[t[2]];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-300) continue;  // vertical: no height of its own
    const int i0 =
        std::max(0, int(std::floor((std::min({a.x(), b.x(), c.x()}) - low.x()) / spacing)));
    const int i1 = std::min(grid.columns - 1,
                            int(std::ceil((std::max({a.x(), b.x(), c.x()}) - low.x()) / spacing)));
    const int j0 =
        std::max(0, int(std::floor((std::min({a.y(), b.y(), c.y()}) - low.y()) / spacing)));
    const int j1 = std::min(grid.rows - 1,
                            int(std::ceil((std::max({a.y(), b.y(), c.y()}) - low.y()) / spacing)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const double x = low.x() + i * spacing, y = low.y() + j * spacing;
        const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
        const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
        if (u < -kEdgeTolerance || v < -kEdgeTolerance || u + v > 1 + kEdgeTolerance) continue;
        const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
        double& h = grid.heights[std::size_t(j) * grid.columns + i];
        h = std::max(h, z);
      }
    }
  }
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.columns; ++i)
      if (grid.heights[std::size_t(j) * grid.columns + i] == kNone) {
        throw ConfigError(std::string(source), 0, "",
                          "terrain has no surface above grid point (" +
                              std::to_string(low.x() + i * spacing) + ", " +
                              std::to_string(low.y() + j * spacing) +
                              "): a heightfield needs a terrain covering its rectangle");
      }
  return grid;
}

OwnedShape MakeHeightfieldShape(const HeightGrid& grid, Vector3* shape_center) {
  if (grid.columns < 2 || grid.rows < 2 || !(grid.spacing_x > 0) || !(grid.spacing_y > 0) ||
      grid.heights.size() != std::size_t(grid.columns) * std::size_t(grid.rows) ||
      !grid.origin.allFinite()) {
    throw std::invalid_argument(
        "MakeHeightfieldShape: need columns, rows >= 2, positive spacings and columns*rows "
        "heights");
  }
  OwnedShape owned;
  auto& heights = Builder::scalars(owned);
  heights.reserve(grid.heights.size());
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (double h : grid.heights) {
    if (!std::isfinite(h)) throw std::invalid_argument("MakeHeightfieldShape: non-finite height");
    heights.push_back(btScalar(h));
    low = std::min(low, h);
    high = std::max(high, h);
  }
  if (high == low) high = low + 1e-3;  // Bullet needs a non-empty height range
  // Bullet reads heights[row * width + column] with x along the width (up axis 2 = z).
  auto shape = std::make_unique<btHeightfieldTerrainShape>(grid.columns, grid.rows, heights.data(),
                                                           btScalar(low), btScalar(high), 2, false);
  shape->setLocalScaling(btVector3(btScalar(grid.spacing_x), btScalar(grid.spacing_y), 1));
  if (shape_center != nullptr) {
    // Bullet puts the local origin at the centre of the grid's bounding box.
    *shape_center =
        grid.origin + Vector3(0.5 * (grid.columns - 1) * grid.spacing_x,
                              0.5 * (grid.rows - 1) * grid.spacing_y, 0.5 * (low + high));
  }
  Builder::SetRoot(owned, std::move(shape), 1);
  return owned;
}

OwnedShape RecenterShape(OwnedShape shape, const Vector3& center_of_mass) {
  if (shape.shape() == nullptr) throw std::invalid_argument("RecenterShape: empty shape");
  if (!center_of_mass.allFinite()) {
    throw std::invalid_argument("RecenterShape: centre of mass is not finite");
  }
  OwnedShape owned;
  auto compound = std::make_unique<btCompoundShape>(false, 1);
  btTransform X_BM;  // pose of the mesh frame M in the body frame B (origin at the CG)
  X_BM.setIdentity();
  X_BM.setOrigin(ToBullet(Vector3(-center_of_mass)));
  compound->addChildShape(X_BM, shape.shape());
  const int parts = shape.part_count();
  Builder::SetInner(owned, std::move(shape));
  Builder::SetRoot(owned, std::move(compound), parts);
  return owned;
}

}  // namespace avalon
