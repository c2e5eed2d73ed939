// Stage 3, split_faces: golden pieces of random star-shaped polygons. The candidate search may
// skip work (chords whose every score is above the best so far, docs/algorithms.md §3) but must
// choose exactly what the full search chose: same faces, same nodes, to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/validate.hpp"
#include "mesh/polygon_generators.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

/// Polygon k: 12 + 4k vertices at sorted random angles, radii in [0.4, 1) (std::mt19937_64
/// seeded 1222 + k, doubles from its top 53 bits).
geometry::Polygon random_star(int k) {
  std::mt19937_64 rng(1222 + k);
  auto u = [&] { return test::unit_double(rng); };
  const int n = 12 + 4 * k;
  std::vector<double> theta(n);
  for (int i = 0; i < n; ++i) theta[i] = 2.0 * std::numbers::pi * (i + 0.8 * u()) / n;
  geometry::RawRing ring;
  for (int i = 0; i < n; ++i) {
    const double r = 0.4 + 0.6 * u();
    ring.points.push_back({r * std::cos(theta[i]), r * std::sin(theta[i])});
  }
  return geometry::validate(geometry::RawPolygon{"<star " + std::to_string(k) + ">", {ring}})
      .polygon;
}

/// What split_faces left: its live faces, their half-edges, and a checksum of the live nodes'
/// coordinates (summed in node order, so equal only for the same nodes in the same order).
struct Signature {
  std::size_t faces = 0, halfedges = 0;
  double checksum = 0.0;
};

Signature split_signature(int k) {
  MeshOptions options;
  options.size = 0.04;
  options.threads = 1;
  options.smooth = false;
  Signature sig;
  const StageObserver observe = [&](const char* stage, const Dcel& dcel) {
    if (std::string(stage) != "split_faces") return;
    for (std::uint32_t f = 0; f < dcel.face_capacity(); ++f)
      if (!dcel.is_removed(FaceId{f}) && FaceId{f} != kOuter) {
        ++sig.faces;
        sig.halfedges += dcel.face_size(FaceId{f});
      }
    for (std::uint32_t v = 0; v < dcel.node_capacity(); ++v)
      if (!dcel.is_removed(NodeId{v})) {
        const Point2 p = dcel.point(NodeId{v});
        sig.checksum += 0.7 * p.x + 1.3 * p.y + 1e-3 * v;
      }
  };
  (void)mesh_polygon_dcel(random_star(k), options, nullptr, {}, observe);
  return sig;
}

struct Golden {
  int polygon;
  std::size_t faces, halfedges;
  double checksum;
};

// Recorded with the full candidate search (the cost-floor skip disabled), needle tips
// subdivided with matched distances.
constexpr Golden kGolden[] = {
    {0, 133, 1424, 351.18582926699736},  {1, 121, 1512, 185.36885110963061},
    {2, 124, 1356, 206.84095372272694},  {3, 144, 1630, 301.69254448028772},
    {4, 151, 1590, 281.89182878480068},  {5, 207, 1940, 309.65712242541531},
    {6, 197, 1880, 260.39627028250817},  {7, 156, 1640, 285.64250107168681},
    {8, 190, 1700, 355.90411574310195},  {9, 177, 1710, 246.21282578400795},
    {10, 200, 1878, 349.10497662234121}, {11, 228, 2096, 489.15086988125404},
};

TEST(SplitFacesGolden, RandomStarsKeepTheFullSearchsPieces) {
  for (const Golden& g : kGolden) {
    SCOPED_TRACE("polygon " + std::to_string(g.polygon));
    const Signature s = split_signature(g.polygon);
    EXPECT_EQ(s.faces, g.faces);
    EXPECT_EQ(s.halfedges, g.halfedges);
    EXPECT_EQ(s.checksum, g.checksum);
  }
}

}  // namespace
}  // namespace quadra::mesh
