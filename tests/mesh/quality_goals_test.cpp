// The direct mesher's quality goals (issue 3) on every shared polygon at about 1e4 and 1e5
// quads, as a golden table: the goals from Gmsh 4.8.4's figures in gmsh-anchor.csv, our mesh
// measured by mesh_quality (meshcheck's definitions). A change that costs quality below Gmsh on
// any polygon fails here, not only in the benchmark's table.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// One row of goals: polygon, target quad count, and the figures ours must reach.
struct Goal {
  const char* polygon;
  int target;        ///< a = sqrt(area / target), the anchor's rule
  double sj_min;     ///< Gmsh's better min SJ, or 0.9 sin(smallest input angle) if under 40°
  double sj_p01;     ///< Gmsh's better 1st percentile of SJ
  double sj_mean;    ///< Gmsh's better mean SJ
  double irregular;  ///< Gmsh Blossom's share of irregular interior nodes
};

// From ../shared/data/polygons/gmsh-anchor.csv (both settings, Mesh.Algorithm 8) and the
// polygons' smallest interior angles (britain 6.293°, iceland 10.756°, norway 0.4357°,
// randsimple1000 0.5864°, randstar200 0.8447°, star5 36.004°): bench/quality_goals.py prints
// this table.
constexpr Goal kGoals[] = {
    {"britain", 10000, 0.098651, 0.6883, 0.9574, 0.1202},
    {"britain", 100000, 0.098651, 0.7772, 0.9800, 0.0451},
    {"comb10", 10000, 0.641100, 0.7810, 0.9923, 0.0243},
    {"comb10", 100000, 0.659200, 0.8934, 0.9961, 0.0196},
    {"degenerate", 10000, 0.663700, 0.8821, 0.9951, 0.0127},
    {"degenerate", 100000, 0.504000, 0.9783, 0.9983, 0.0031},
    {"floorplan", 10000, 0.999900, 1.0000, 1.0000, 0.0000},
    {"floorplan", 100000, 0.657100, 0.9900, 0.9996, 0.0006},
    {"iceland", 10000, 0.167966, 0.7145, 0.9648, 0.0943},
    {"iceland", 100000, 0.167966, 0.7863, 0.9813, 0.0393},
    {"lshape", 10000, 0.999900, 1.0000, 1.0000, 0.0000},
    {"lshape", 100000, 0.999900, 1.0000, 1.0000, 0.0000},
    {"ngon11", 10000, 0.677300, 0.8044, 0.9799, 0.0729},
    {"ngon11", 100000, 0.637000, 0.8271, 0.9871, 0.0328},
    {"norway", 10000, 0.006844, 0.4315, 0.9231, 0.2338},
    {"norway", 100000, 0.006844, 0.7306, 0.9688, 0.0826},
    {"randsimple1000", 10000, 0.009211, 0.3433, 0.8911, 0.2949},
    {"randsimple1000", 100000, 0.009211, 0.6811, 0.9618, 0.1105},
    {"randstar200", 10000, 0.013267, 0.3235, 0.9321, 0.1365},
    {"randstar200", 100000, 0.013267, 0.6883, 0.9752, 0.0485},
    {"spiral", 10000, 0.581000, 0.7480, 0.9820, 0.0576},
    {"spiral", 100000, 0.619100, 0.8404, 0.9927, 0.0208},
    {"square", 10000, 0.999900, 1.0000, 1.0000, 0.0000},
    {"square", 100000, 0.999900, 1.0000, 1.0000, 0.0000},
    {"star5", 10000, 0.529062, 0.6929, 0.9586, 0.0711},
    {"star5", 100000, 0.529062, 0.7695, 0.9827, 0.0291},
};

/// How gtest prints a row (instead of its bytes).
void PrintTo(const Goal& g, std::ostream* os) {
  *os << g.polygon << " at " << g.target << " quads";
}

/// The anchor's figures have four decimals: a value equal to ours up to that rounding is met.
constexpr double kCsvRounding = 5e-5;

class QualityGoal : public ::testing::TestWithParam<Goal> {};

TEST_P(QualityGoal, MeetsGmshOnEveryMeasure) {
  const Goal& g = GetParam();
  const auto polygon = geometry::validate(geometry::read_polygon(std::string(QUADRA_TEST_DATA_DIR) +
                                                                 "/" + g.polygon + ".poly.txt"))
                           .polygon;
  MeshOptions options;
  options.size = std::sqrt(estimate_quads(polygon, 1.0) / g.target);
  const QualityReport q = mesh_quality(mesh_polygon(polygon, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GE(q.scaled_jacobian.min, g.sj_min - kCsvRounding);
  EXPECT_GE(q.scaled_jacobian.p01, g.sj_p01 - kCsvRounding);
  EXPECT_GE(q.scaled_jacobian.mean, g.sj_mean - kCsvRounding);
  EXPECT_LE(q.irregular_fraction, g.irregular + kCsvRounding);
  // The quad count near the target (the boundary-heavy polygons give more: up to 38% at 1e4,
  // norway, whose boundary segments are many of the quads and whose dense runs get graded
  // chords, 11% at 1e5).
  EXPECT_GT(double(q.quads), 0.95 * g.target);
  EXPECT_LT(double(q.quads), (g.target < 100000 ? 1.45 : 1.15) * g.target);
}

INSTANTIATE_TEST_SUITE_P(SharedPolygons, QualityGoal, ::testing::ValuesIn(kGoals),
                         [](const ::testing::TestParamInfo<Goal>& info) {
                           return std::string(info.param.polygon) + "_" +
                                  std::to_string(info.param.target);
                         });

}  // namespace
}  // namespace quadra::mesh
