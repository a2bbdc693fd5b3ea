// The DSRV: a 15 m x 2.4 m body of revolution with four thruster tunnels cut through it (two
// forward, two aft; vertical and transverse, thesis Figure 1), the mating skirt ring under the
// centre sphere and the propulsor shroud at the stern as separate closed (concave) parts.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "assets.h"
#include "shapes.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = 0.3048;  // [m]

// Hull (docs/references.md 3.1: 15 m long, 8 ft = 2.4 m diameter; origin at mid-length).
constexpr double kLength = 15.0;
constexpr double kRadius = 1.2;
constexpr double kBowTip = 0.5 * kLength;  // 7.5 m
constexpr double kBowLength = 1.5;         // Assumption: elliptical bow fairing.
constexpr double kMidbodyForward = kBowTip - kBowLength;
constexpr double kMidbodyAft = -6.0;     // Assumption: where the tail taper starts.
constexpr double kTailEnd = -7.1;        // Assumption: flat propeller-hub face.
constexpr double kTailEndRadius = 0.35;  // Assumption.

// Thrusters: positions from the thesis's DSRV_obj constructor, in feet from the CG (taken here
// as mid-length): forward transverse 19.0 ft, forward vertical 21.7 ft; the aft ones are
// illegible in the scan and are taken as the mirror images.
constexpr double kTransverseX = 19.0 * kFoot;  // 5.791 m
constexpr double kVerticalX = 21.7 * kFoot;    // 6.614 m
constexpr double kTunnelHalfLength = 0.25;     // Assumption: 0.5 m ducts, along x.
constexpr double kTunnelHalfAngle = 15.0;      // [deg] Half-width around the hull, one 24th turn.

// Mating skirt (docs/references.md 3.1: under the centre sphere; clear diameter ~53 in = 1.35 m,
// low confidence).
constexpr double kSkirtX = 0.0;
constexpr double kSkirtInnerRadius = 0.675;
constexpr double kSkirtOuterRadius = 0.775;  // Assumption: 0.1 m wall.
constexpr double kSkirtDepth = 0.6;          // Assumption: rim 0.6 m below the keel.
constexpr double kSkirtRimZ = -kRadius - kSkirtDepth;

// Propulsor shroud (docs/references.md 3.1: propeller in a movable control shroud).
constexpr double kShroudLeadingX = -6.95;            // Assumption.
constexpr double kShroudTrailingX = -0.5 * kLength;  // Shroud ends the 15 m overall length.
constexpr double kShroudInnerRadius = 0.75;          // Assumption.
constexpr double kShroudOuterRadius = 0.86;          // Assumption.
constexpr double kPropellerX = -7.2;                 // Assumption: inside the shroud.

// Pressure spheres (docs/references.md 3.1: three 7.5 ft = 2.29 m spheres; spacing assumed).
constexpr double kSphereDiameter = 2.29;
constexpr double kSphereSpacing = 2.6;

double HullRadius(double x) {
  if (x >= kMidbodyForward) {
    const double u = (x - kMidbodyForward) / kBowLength;
    return kRadius * std::sqrt(std::max(0.0, 1.0 - u * u));
  }
  if (x >= kMidbodyAft) return kRadius;
  const double s = (kMidbodyAft - x) / (kMidbodyAft - kTailEnd);
  return kTailEndRadius + (kRadius - kTailEndRadius) * (1.0 - s * s);
}

struct Tunnel {
  double x;
  bool vertical;
};

const Tunnel kTunnels[] = {
    {kTransverseX, false}, {kVerticalX, true}, {-kTransverseX, false}, {-kVerticalX, true}};

// Hull stations: the tunnel edges and centres exactly, the bow on even steps of the ellipse
// angle, even fill elsewhere; fill closer than 0.08 m to a key station is dropped.
std::vector<double> HullStations(const Detail& detail) {
  std::vector<double> keys = {kTailEnd, kMidbodyAft, kMidbodyForward};
  for (const Tunnel& t : kTunnels) {
    keys.insert(keys.end(), {t.x - kTunnelHalfLength, t.x, t.x + kTunnelHalfLength});
  }
  std::vector<double> extra;
  for (int k = 1; k < detail.arc_steps; ++k) {
    extra.push_back(kMidbodyForward + kBowLength * std::sin(0.5 * kPi * k / detail.arc_steps));
  }
  for (double x : extra) {
    const bool near_key =
        std::any_of(keys.begin(), keys.end(), [x](double key) { return std::abs(key - x) < 0.08; });
    if (!near_key) keys.push_back(x);
  }
  // Fill the midbody and tail; the bow is fine enough from the ellipse steps.
  std::vector<double> stations = FillStations(keys, detail.max_spacing);
  std::vector<double> tail = FillStations({kTailEnd, kMidbodyAft}, 0.4 * detail.max_spacing);
  for (double x : tail) {
    const bool near = std::any_of(stations.begin(), stations.end(),
                                  [x](double s) { return std::abs(s - x) < 0.08; });
    if (!near) stations.push_back(x);
  }
  std::sort(stations.begin(), stations.end());
  return stations;
}

// Adds the hull of revolution with the four tunnels: the tunnel quads are left out of the hull
// grid and each hole is joined to its mirror image on the far side by straight walls.
void AddHull(AssetMesh& mesh, const Detail& detail) {
  const std::size_t first_triangle = mesh.triangles.size();
  const int n_seg = detail.segments;
  const int half_width = static_cast<int>(std::lround(kTunnelHalfAngle / 360.0 * n_seg));
  const std::vector<double> stations = HullStations(detail);

  std::vector<ProfilePoint> profile;
  profile.push_back({kTailEnd, 0.0});  // Flat hub face, fanned from the axis.
  for (double x : stations) profile.push_back({x, HullRadius(x)});
  profile.push_back({kBowTip, 0.0});
  // profile[i] for i in 1..stations.size() is stations[i - 1].

  // The quads (band i, segment j) of each tunnel's two openings, and how a segment index maps
  // to its opposite opening (transverse: theta -> pi - theta; vertical: theta -> -theta).
  struct Opening {
    std::vector<std::pair<int, int>> quads;
    int tunnel;
  };
  std::vector<Opening> openings;
  auto wrap = [n_seg](int j) { return ((j % n_seg) + n_seg) % n_seg; };
  for (int t = 0; t < 4; ++t) {
    const Tunnel& tunnel = kTunnels[t];
    const int centre = tunnel.vertical ? n_seg / 4 : 0;
    Opening opening{{}, t};
    for (int i = 1; i + 1 < static_cast<int>(profile.size()) - 1; ++i) {
      if (profile[i].s < tunnel.x - kTunnelHalfLength - 1e-9 ||
          profile[i + 1].s > tunnel.x + kTunnelHalfLength + 1e-9) {
        continue;
      }
      for (int j = centre - half_width; j < centre + half_width; ++j) {
        opening.quads.push_back({i, wrap(j)});
      }
    }
    openings.push_back(opening);
  }
  auto mirror = [&](int t, int j) {
    return kTunnels[t].vertical ? wrap(n_seg - j) : wrap(n_seg / 2 - j);
  };
  std::map<std::pair<int, int>, bool> skipped;
  for (const Opening& o : openings) {
    for (const auto& [i, j] : o.quads) {
      skipped[{i, j}] = true;
      // The opposite opening: segment j spans angles j..j+1, its image spans m(j+1)..m(j).
      skipped[{i, mirror(o.tunnel, j + 1)}] = true;
    }
  }
  const RevolvedGrid grid =
      AddSolidOfRevolution(mesh, profile, n_seg, FrameAlongX(), [&](int i, int j) {
        return skipped.count({i, j}) > 0;
      });

  // Tunnel walls: the boundary edges (u -> v) of the near opening as the removed quads ran them,
  // joined to the far opening by the quad u, v, v', u'.
  for (const Opening& o : openings) {
    std::map<std::pair<std::pair<int, int>, std::pair<int, int>>, int> edges;
    for (const auto& [i, j] : o.quads) {
      const std::pair<int, int> a{i, j}, b{i, wrap(j + 1)}, c{i + 1, wrap(j + 1)}, d{i + 1, j};
      const std::pair<int, int> loop[4] = {a, b, c, d};
      for (int k = 0; k < 4; ++k) {
        const auto& from = loop[k];
        const auto& to = loop[(k + 1) % 4];
        if (edges.count({to, from}) > 0) {
          edges.erase({to, from});
        } else {
          ++edges[{from, to}];
        }
      }
    }
    for (const auto& [edge, count] : edges) {
      (void)count;
      const auto& [from, to] = edge;
      const int u = grid.rings[from.first][from.second];
      const int v = grid.rings[to.first][to.second];
      const int u_far = grid.rings[from.first][mirror(o.tunnel, from.second)];
      const int v_far = grid.rings[to.first][mirror(o.tunnel, to.second)];
      mesh.AddQuad(u, v, v_far, u_far);
    }
  }
  OrientOutward(mesh, first_triangle);
}

// The skirt ring: its rim is flat at kSkirtRimZ, its top follows the hull's polygonal bottom, so
// that it touches the hull without overlapping it.
void AddSkirt(AssetMesh& mesh, const Detail& detail) {
  const std::vector<ProfilePoint> section = {{kSkirtRimZ, kSkirtInnerRadius},
                                             {kSkirtRimZ, kSkirtOuterRadius},
                                             {-0.8, kSkirtOuterRadius},
                                             {-0.8, kSkirtInnerRadius}};
  const RevolvedGrid grid =
      AddRing(mesh, section, detail.segments, FrameAlongZ(Eigen::Vector3d(kSkirtX, 0.0, 0.0)));
  for (int i : {2, 3}) {
    for (int v : grid.rings[i]) {
      Eigen::Vector3d& p = mesh.vertices[v];
      p.z() = PolygonBoundaryHeight(kRadius, detail.segments, p.y(), false);
    }
  }
}

// The shroud: a duct of cambered section around the propeller.
void AddShroud(AssetMesh& mesh, const Detail& detail) {
  const double lead = kShroudLeadingX, trail = kShroudTrailingX;
  const double chord = lead - trail;
  const std::vector<ProfilePoint> section = {
      {lead, 0.80},
      {lead - 0.1 * chord, kShroudOuterRadius - 0.005},
      {lead - 0.5 * chord, kShroudOuterRadius},
      {trail, 0.83},
      {trail, 0.78},
      {lead - 0.5 * chord, kShroudInnerRadius},
      {lead - 0.1 * chord, 0.76},
  };
  AddRing(mesh, section, detail.segments, FrameAlongX());
}

}  // namespace

AssetMesh BuildDsrv(const Detail& detail) {
  AssetMesh mesh;
  AddHull(mesh, detail);
  AddSkirt(mesh, detail);
  AddShroud(mesh, detail);
  return mesh;
}

Bounds DsrvBounds() {
  Bounds b;
  b.min = Eigen::Vector3d(-0.5 * kLength, -kRadius, kSkirtRimZ);
  b.max = Eigen::Vector3d(0.5 * kLength, kRadius, kRadius);
  return b;
}

std::string DsrvFeatures() {
  std::string t;
  t +=
      "# ---------------------------------------------------------------------------------------\n";
  t += "# DSRV (dsrv_hull.off physics, dsrv_render.off render). Frame FLU, origin on the hull "
       "axis\n";
  t += "# at mid-length. The mesh holds three closed parts: the hull with its four thruster\n";
  t +=
      "# tunnels, the mating skirt ring (touching the hull from below) and the propulsor shroud.\n";
  t += "[dsrv]\n";
  t += "length = " + Num(kLength) + "  # overall, bow tip to shroud trailing edge [m]\n";
  t += "hull_diameter = " + Num(2.0 * kRadius) + "  # [m]\n";
  t += "height = " + Num(kRadius - kSkirtRimZ) + "  # keel-to-top plus skirt [m]\n";
  const Bounds b = DsrvBounds();
  t += "bounds_min = " + Vec(b.min.x(), b.min.y(), b.min.z()) + "  # [m]\n";
  t += "bounds_max = " + Vec(b.max.x(), b.max.y(), b.max.z()) + "  # [m]\n\n";
  t += "[dsrv.skirt]\n";
  t += "rim_centre = " + Vec(kSkirtX, 0.0, kSkirtRimZ) + "  # centre of the flat rim [m]\n";
  t += "axis = " + Vec(0.0, 0.0, -1.0) + "  # out of the skirt, toward the seat it mates with\n";
  t += "rim_inner_radius = " + Num(kSkirtInnerRadius) + "  # clear opening [m]\n";
  t += "rim_outer_radius = " + Num(kSkirtOuterRadius) + "  # [m]\n";
  t += "depth_below_keel = " + Num(kSkirtDepth) + "  # [m]\n\n";
  t += "[dsrv.propulsor]\n";
  t += "position = " + Vec(kPropellerX, 0.0, 0.0) + "  # propeller disc centre [m]\n";
  t += "axis = " + Vec(1.0, 0.0, 0.0) + "  # shaft axis, forward\n";
  t += "shroud_leading_x = " + Num(kShroudLeadingX) + "  # [m]\n";
  t += "shroud_trailing_x = " + Num(kShroudTrailingX) + "  # [m]\n";
  t += "shroud_inner_radius = " + Num(kShroudInnerRadius) + "  # [m]\n";
  t += "shroud_outer_radius = " + Num(kShroudOuterRadius) + "  # [m]\n\n";
  const char* names[] = {"forward_transverse", "forward_vertical", "aft_transverse",
                         "aft_vertical"};
  for (int k = 0; k < 4; ++k) {
    const Tunnel& tunnel = kTunnels[k];
    t += "[[dsrv.thrusters]]  # thesis Figure 1; tunnel through the hull along its axis\n";
    t += "name = \"" + std::string(names[k]) + "\"\n";
    t += "position = " + Vec(tunnel.x, 0.0, 0.0) + "  # tunnel centre, on the hull axis [m]\n";
    t += "axis = " +
         (tunnel.vertical ? Vec(0.0, 0.0, 1.0) + "  # vertical (up)"
                          : Vec(0.0, 1.0, 0.0) + "  # transverse (to port)") +
         "\n";
    t += "tunnel_length_x = " + Num(2.0 * kTunnelHalfLength) + "  # fore-and-aft width [m]\n";
    t += "tunnel_half_angle_deg = " + Num(kTunnelHalfAngle) +
         "  # opening spans +-this around the hull [deg]\n\n";
  }
  const double xs[] = {kSphereSpacing, 0.0, -kSphereSpacing};
  const char* spheres[] = {"forward", "centre", "aft"};
  for (int k = 0; k < 3; ++k) {
    t += "[[dsrv.pressure_spheres]]  # inside the free-flooding fairing; spacing assumed\n";
    t += "name = \"" + std::string(spheres[k]) + "\"\n";
    t += "centre = " + Vec(xs[k], 0.0, 0.0) + "  # [m]\n";
    t += "diameter = " + Num(kSphereDiameter) + "  # [m]\n\n";
  }
  return t;
}

}  // namespace avalon
