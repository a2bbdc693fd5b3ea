// The Los Angeles-class-like submarine: a 110.3 m x 10.06 m body of revolution with sail, sail
// planes, stern planes, upper and lower rudder, and rescue-hatch seats fore and aft on the top of
// the pressure hull (raised flat annular rings around the 25-inch upper access hatch).
#include <cmath>

#include "assets.h"
#include "shapes.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Hull (docs/references.md 3.3: 362 ft = 110.3 m long, 33 ft = 10.06 m beam).
constexpr double kLength = 110.3;
constexpr double kRadius = 0.5 * 10.06;
constexpr double kBowTip = 0.5 * kLength;
constexpr double kBowLength = 14.0;  // Assumption: elliptical bow.
constexpr double kMidbodyForward = kBowTip - kBowLength;
constexpr double kMidbodyAft = -17.0;  // Assumption: start of the stern taper.
constexpr double kSternEnd = -kBowTip;
constexpr double kSternEndRadius = 0.8;  // Assumption: hub face ahead of the propeller.

// Sail (assumptions, proportioned from public profile drawings of the class).
constexpr double kSailLeadingX = 27.0;
constexpr double kSailTrailingX = 14.0;
constexpr double kSailHalfWidth = 1.3;
constexpr double kSailTopZ = kRadius + 6.1;
// Sail planes (assumptions).
constexpr double kSailPlaneLeadingX = 25.3;
constexpr double kSailPlaneTrailingX = 22.8;
constexpr double kSailPlaneZ = 9.6;
constexpr double kSailPlaneHalfThickness = 0.18;
constexpr double kSailPlaneSpan = 3.5;  // Beyond the sail side.
// Stern planes and rudders (assumptions): cruciform, roots buried in the tapering hull.
constexpr double kTailLeadingX = -47.0;
constexpr double kTailTrailingX = -50.5;
constexpr double kTailHalfThickness = 0.25;
constexpr double kTailRoot = 1.0;  // Inside the hull (its radius is 1.77-2.42 m there).
constexpr double kTailTip = 6.5;

// Rescue-hatch seats: 25-inch (0.64 m) upper access hatch (docs/references.md 3.1); the seat is a
// flat annulus around it. Outer diameter, height and positions are assumptions: wide enough for
// the DSRV's 1.55 m skirt rim, and far enough from the sail for the 15 m DSRV to mate.
constexpr double kSeatInnerRadius = 0.5 * 25.0 * 0.0254;  // 0.3175 m
constexpr double kSeatOuterRadius = 0.85;
constexpr double kSeatTopZ = kRadius + 0.15;
constexpr double kForwardSeatX = 38.5;
constexpr double kAftSeatX = -10.0;

double HullRadius(double x) {
  if (x >= kMidbodyForward) {
    const double u = (x - kMidbodyForward) / kBowLength;
    return kRadius * std::sqrt(std::max(0.0, 1.0 - u * u));
  }
  if (x >= kMidbodyAft) return kRadius;
  const double s = (kMidbodyAft - x) / (kMidbodyAft - kSternEnd);
  return kSternEndRadius + (kRadius - kSternEndRadius) * (1.0 - s * s);
}

void AddHull(AssetMesh& mesh, const Detail& detail) {
  const std::size_t first_triangle = mesh.triangles.size();
  std::vector<double> keys = {kSternEnd, kMidbodyAft, kMidbodyForward};
  for (int k = 1; k < detail.arc_steps; ++k) {
    keys.push_back(kMidbodyForward + kBowLength * std::sin(0.5 * kPi * k / detail.arc_steps));
  }
  std::vector<double> stations = FillStations(keys, detail.max_spacing);
  std::vector<ProfilePoint> profile = {{kSternEnd, 0.0}};
  for (double x : stations) profile.push_back({x, HullRadius(x)});
  profile.push_back({kBowTip, 0.0});
  AddSolidOfRevolution(mesh, profile, detail.segments, FrameAlongX());
  OrientOutward(mesh, first_triangle);
}

// The sail: a stadium section lofted from the hull's polygonal top (so it sits on the hull
// without overlapping) to its flat top.
void AddSail(AssetMesh& mesh, const Detail& detail) {
  const double r = kSailHalfWidth;
  const double front = kSailLeadingX - r, back = kSailTrailingX + r;
  std::vector<Eigen::Vector2d> plan;
  const int steps = 2 * detail.arc_steps;
  for (int k = 0; k <= steps; ++k) {  // Front half circle, port side to starboard through +x.
    const double a = 0.5 * kPi - kPi * k / steps;
    plan.emplace_back(front + r * std::cos(a), r * std::sin(a));
  }
  for (int k = 0; k <= steps; ++k) {  // Back half circle, starboard to port through -x.
    const double a = -0.5 * kPi - kPi * k / steps;
    plan.emplace_back(back + r * std::cos(a), r * std::sin(a));
  }
  std::vector<Eigen::Vector3d> root, top;
  for (const auto& p : plan) {
    root.emplace_back(p.x(), p.y(), PolygonBoundaryHeight(kRadius, detail.segments, p.y(), true));
    top.emplace_back(p.x(), p.y(), kSailTopZ);
  }
  // The root cap's centre vertex (added by AddLoft after the two sections) goes onto the hull
  // top too, so the cap follows the hull instead of dipping into it.
  const int root_centre = static_cast<int>(mesh.vertices.size() + 2 * plan.size());
  AddLoft(mesh, {root, top});
  mesh.vertices[root_centre].z() =
      PolygonBoundaryHeight(kRadius, detail.segments, mesh.vertices[root_centre].y(), true);
}

// A plane of hexagonal section: chord from leading_x to trailing_x, half thickness h, lofted
// along `span_axis` (1 = y, 2 = z) from `root` to `tip` at the given offset on the third axis.
void AddPlane(AssetMesh& mesh, double leading_x, double trailing_x, double h, int span_axis,
              double root, double tip, double offset) {
  const double c = leading_x - trailing_x;
  const double xs[6] = {leading_x,  leading_x - 0.2 * c,  trailing_x + 0.2 * c,
                        trailing_x, trailing_x + 0.2 * c, leading_x - 0.2 * c};
  const double ts[6] = {0.0, h, h, 0.0, -h, -h};
  std::vector<std::vector<Eigen::Vector3d>> sections(2);
  for (int end = 0; end < 2; ++end) {
    const double along = end == 0 ? root : tip;
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d p(xs[k], 0.0, 0.0);
      p[span_axis] = along;
      p[3 - span_axis] = offset + ts[k];
      sections[end].push_back(p);
    }
  }
  AddLoft(mesh, sections);
}

// A hatch seat: flat top at kSeatTopZ, bottom following the hull's polygonal top.
void AddSeat(AssetMesh& mesh, const Detail& detail, double x) {
  const std::vector<ProfilePoint> section = {{kRadius - 0.3, kSeatInnerRadius},
                                             {kRadius - 0.3, kSeatOuterRadius},
                                             {kSeatTopZ, kSeatOuterRadius},
                                             {kSeatTopZ, kSeatInnerRadius}};
  const RevolvedGrid grid =
      AddRing(mesh, section, detail.segments, FrameAlongZ(Eigen::Vector3d(x, 0.0, 0.0)));
  for (int i : {0, 1}) {
    for (int v : grid.rings[i]) {
      Eigen::Vector3d& p = mesh.vertices[v];
      p.z() = PolygonBoundaryHeight(kRadius, detail.segments, p.y(), true);
    }
  }
}

}  // namespace

AssetMesh BuildSubmarine(const Detail& detail) {
  AssetMesh mesh;
  AddHull(mesh, detail);
  AddSail(mesh, detail);
  for (double side : {1.0, -1.0}) {
    AddPlane(mesh, kSailPlaneLeadingX, kSailPlaneTrailingX, kSailPlaneHalfThickness, 1,
             side * kSailHalfWidth, side * (kSailHalfWidth + kSailPlaneSpan), kSailPlaneZ);
    AddPlane(mesh, kTailLeadingX, kTailTrailingX, kTailHalfThickness, 1, side * kTailRoot,
             side * kTailTip, 0.0);
    AddPlane(mesh, kTailLeadingX, kTailTrailingX, kTailHalfThickness, 2, side * kTailRoot,
             side * kTailTip, 0.0);
  }
  AddSeat(mesh, detail, kForwardSeatX);
  AddSeat(mesh, detail, kAftSeatX);
  return mesh;
}

Bounds SubmarineBounds() {
  Bounds b;
  b.min = Eigen::Vector3d(-0.5 * kLength, -kTailTip, -kTailTip);
  b.max = Eigen::Vector3d(0.5 * kLength, kTailTip, kSailTopZ);
  return b;
}

std::string SubmarineFeatures() {
  std::string t;
  t +=
      "# ---------------------------------------------------------------------------------------\n";
  t += "# Submarine (submarine.off physics, submarine_render.off render). Frame FLU, origin on "
       "the\n";
  t += "# hull axis at mid-length. Closed parts: hull, sail, two sail planes, two stern planes,\n";
  t += "# upper and lower rudder, two hatch seats. The sail and the seats touch the hull; the\n";
  t += "# planes and rudders are buried in it at the root (use it as a static triangle mesh).\n";
  t += "[submarine]\n";
  t += "length = " + Num(kLength) + "  # [m]\n";
  t += "hull_diameter = " + Num(2.0 * kRadius) + "  # [m]\n";
  t += "sail_top_z = " + Num(kSailTopZ) + "  # [m]\n";
  const Bounds b = SubmarineBounds();
  t += "bounds_min = " + Vec(b.min.x(), b.min.y(), b.min.z()) + "  # [m]\n";
  t += "bounds_max = " + Vec(b.max.x(), b.max.y(), b.max.z()) + "  # [m]\n\n";
  const char* names[] = {"forward", "aft"};
  const double xs[] = {kForwardSeatX, kAftSeatX};
  for (int k = 0; k < 2; ++k) {
    t += "[[submarine.hatch_seats]]  # flat annulus around the upper access hatch\n";
    t += "name = \"" + std::string(names[k]) + "\"\n";
    t += "centre = " + Vec(xs[k], 0.0, kSeatTopZ) + "  # centre of the flat top face [m]\n";
    t += "normal = " + Vec(0.0, 0.0, 1.0) + "  # up, out of the seat\n";
    t += "inner_radius = " + Num(kSeatInnerRadius) + "  # hatch opening, 25 in diameter [m]\n";
    t += "outer_radius = " + Num(kSeatOuterRadius) + "  # [m]\n\n";
  }
  return t;
}

}  // namespace avalon
