// Property tests: the mesher's guarantees on 1000+ generated polygons (random star-shaped,
// random simple by 2-opt, random orthogonal, spirals, combs, stars with holes), each at a
// size giving a few hundred quads. Every 50th mesh also goes through meshcheck.py.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "geometry/input_error.hpp"
#include "geometry/validate.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/mesh_guarantees.hpp"
#include "mesh/meshcheck_support.hpp"
#include "mesh/polygon_generators.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

using test::Rings;

double polygon_area(const geometry::Polygon& p) {
  double s = test::twice_area(p.outer.points, p.outer.points[0]);
  for (const auto& h : p.holes) s += test::twice_area(h.points, p.outer.points[0]);
  return 0.5 * s;
}

geometry::RawPolygon raw(const Rings& rings) {
  geometry::RawPolygon r;
  r.source = "<generated>";
  for (const auto& ring : rings)
    r.rings.push_back({ring, std::vector<std::uint32_t>(ring.size(), 0)});
  return r;
}

/// The validated polygon's rings, for the checker's input file.
std::vector<std::vector<Point2>> rings_of(const geometry::Polygon& p) {
  std::vector<std::vector<Point2>> rings{p.outer.points};
  for (const auto& h : p.holes) rings.push_back(h.points);
  return rings;
}

struct Family {
  const char* name;
  std::function<Rings(std::mt19937&, int)> make;
};

TEST(MesherProperties, ThousandGeneratedPolygons) {
  const std::vector<Family> families = {
      {"star", [](std::mt19937& g, int k) { return test::random_star(g, 8 + k % 40); }},
      {"two-opt", [](std::mt19937& g, int k) { return test::random_two_opt(g, 6 + k % 30); }},
      {"orthogonal", [](std::mt19937& g, int k) { return test::random_orthogonal(g, 2 + k % 12); }},
      {"spiral",
       [](std::mt19937&, int k) { return test::spiral(1 + k % 3, 0.04 + 0.01 * (k % 4)); }},
      {"comb",
       [](std::mt19937&, int k) { return test::comb(2 + k % 8, 0.3 + 0.05 * (k % 5), 0.7); }},
      {"star+holes", [](std::mt19937& g,
                        int k) { return test::random_star_with_holes(g, 10 + k % 30, 1 + k % 2); }},
  };
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> quads(80.0, 600.0);
  int meshed = 0, refused = 0, checked_externally = 0;
  const int per_family = 180;
  for (const Family& fam : families) {
    for (int k = 0; k < per_family; ++k) {
      geometry::Polygon p;
      try {
        p = geometry::validate(raw(fam.make(rng, k))).polygon;
      } catch (const geometry::InputError&) {
        ++refused;  // a generator may produce a touching 2-opt polygon; validation refuses it
        continue;
      }
      MeshOptions opt;
      opt.size = std::sqrt(polygon_area(p) / quads(rng));
      const std::string what = std::string(fam.name) + " #" + std::to_string(k);
      QuadMesh m;
      try {
        m = mesh_polygon(p, opt).mesh;
      } catch (const geometry::InputError& e) {
        ++refused;  // e.g. a size larger than the polygon: refused with a message, fine
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": " << e.what();
        continue;
      }
      ++meshed;
      const std::string problem = test::check_guarantees(m, p);
      EXPECT_EQ(problem, "") << what << " a=" << opt.size;
      if (meshed % 50 == 0) {
        const auto dir = std::filesystem::temp_directory_path();
        const auto msh = dir / ("quadra_property_" + std::to_string(meshed) + ".msh");
        const auto poly = dir / ("quadra_property_" + std::to_string(meshed) + ".poly.txt");
        write_msh(msh, m);
        test::write_poly_txt(poly, rings_of(p));
        EXPECT_EQ(test::run_meshcheck(msh, poly), 0) << what << ": " << msh;
        ++checked_externally;
      }
    }
  }
  std::printf("[properties] meshed %d, refused %d, checked by meshcheck %d\n", meshed, refused,
              checked_externally);
  EXPECT_GE(meshed, 1000);
  EXPECT_LE(refused, 60);
  EXPECT_GE(checked_externally, 20);
}

}  // namespace
}  // namespace quadra::mesh
