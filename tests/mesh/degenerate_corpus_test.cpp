// The degenerate-input corpus (tests/data/degenerate/, README.md there): every input is either
// meshed validly at several sizes (checked exactly by check_guarantees and, where its tolerance
// can judge, by meshcheck.py) or refused with the precise message this test expects. Also: the
// CGAL Partition_2 tracker cases and collinear runs meshed from every start vertex; the bundled
// polygons rotated by random angles and reflected; offsets by 1e9 and scalings by 1e-9;
// polygons of 1e5 vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/mesh_guarantees.hpp"
#include "mesh/meshcheck_support.hpp"
#include "mesh/polygon_generators.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

using geometry::Point2;
using test::Rings;

#ifdef QUADRA_SANITIZED_TESTS
constexpr int kBigRing = 20'000;  // the 1e5-vertex inputs, smaller under ASan + UBSan
#else
constexpr int kBigRing = 100'000;
#endif

const std::string kCorpus = std::string(QUADRA_TEST_SOURCE_DIR) + "/data/degenerate/";

const char* kBundled[] = {"square", "lshape",  "floorplan",   "ngon11",         "star5",
                          "comb10", "spiral",  "randstar200", "randsimple1000", "degenerate",
                          "norway", "britain", "iceland"};

/// The bundled polygons whose rotations the mesher fails on today (RotatedKnownFailures).

geometry::RawPolygon raw(const Rings& rings, const std::string& source) {
  geometry::RawPolygon r;
  r.source = source;
  for (const auto& ring : rings)
    r.rings.push_back({ring, std::vector<std::uint32_t>(ring.size(), 0)});
  return r;
}

Rings rings_of(const geometry::RawPolygon& r) {
  Rings out;
  for (const auto& ring : r.rings) out.push_back(ring.points);
  return out;
}

Rings rings_of(const geometry::Polygon& p) {
  Rings rings{p.outer.points};
  for (const auto& h : p.holes) rings.push_back(h.points);
  return rings;
}

Rings read_rings(const std::string& path) { return rings_of(geometry::read_polygon(path)); }

struct Box {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  [[nodiscard]] double extent() const { return std::max(xmax - xmin, ymax - ymin); }
  [[nodiscard]] double diagonal() const { return std::hypot(xmax - xmin, ymax - ymin); }
};

Box box_of(const Rings& rings) {
  Box b;
  for (const auto& r : rings)
    for (const Point2& p : r) {
      b.xmin = std::min(b.xmin, p.x), b.xmax = std::max(b.xmax, p.x);
      b.ymin = std::min(b.ymin, p.y), b.ymax = std::max(b.ymax, p.y);
    }
  return b;
}

/// The shortest distance between two consecutive vertices (the smallest feature, roughly).
double shortest_edge(const Rings& rings) {
  double s = INFINITY;
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i)
      s = std::min(s,
                   std::hypot(r[(i + 1) % r.size()].x - r[i].x, r[(i + 1) % r.size()].y - r[i].y));
  return s;
}

/// What happened to one (input, size).
struct Outcome {
  enum Kind { meshed, refused, bug } kind = bug;
  std::string text;  ///< refusal message, the bug's message, or the guarantee broken ("")
  std::size_t quads = 0;
};

/// Meshes p at size a, checks the guarantees exactly, and with meshcheck when `external`
/// (coordinates shifted by -shift first, which is exact for the 1e9 offsets: Sterbenz).
Outcome mesh_and_check(const geometry::Polygon& p, double a, const std::string& label,
                       bool external, Point2 shift = {0, 0}) {
  Outcome out;
  MeshOptions opt;
  opt.size = a;
  QuadMesh m;
  try {
    m = mesh_polygon(p, opt).mesh;
  } catch (const geometry::InputError& e) {
    out.kind = Outcome::refused;
    out.text = e.what();
    return out;
  } catch (const std::exception& e) {
    out.kind = Outcome::bug;
    out.text = std::string("exception: ") + e.what();
    return out;
  }
  out.quads = m.quads.size();
  out.text = test::check_guarantees(m, p);
  out.kind = out.text.empty() ? Outcome::meshed : Outcome::bug;
  if (out.kind == Outcome::meshed && external) {
    for (Point2& n : m.nodes) n = {n.x - shift.x, n.y - shift.y};
    Rings rings = rings_of(p);
    for (auto& r : rings)
      for (Point2& q : r) q = {q.x - shift.x, q.y - shift.y};
    std::string safe = label;
    std::replace_if(
        safe.begin(), safe.end(), [](char c) { return !std::isalnum(c); }, '_');
    const auto dir = std::filesystem::temp_directory_path();
    const auto msh = dir / ("quadra_degenerate_" + safe + ".msh");
    const auto poly = dir / ("quadra_degenerate_" + safe + ".poly.txt");
    write_msh(msh, m);
    test::write_poly_txt(poly, rings);
    const int rc = test::run_meshcheck(msh, poly);
    if (rc != 0) {
      out.kind = Outcome::bug;
      out.text = "meshcheck exit " + std::to_string(rc) + ", see " + msh.string() + ".log";
    }
  }
  return out;
}

/// The sizes each input is meshed at: a third and a twentieth of the bounding box, and the size
/// giving about 2000 quads; sizes whose estimate exceeds 3e5 quads are left out.
std::vector<double> sizes_for(const geometry::Polygon& p, const Rings& rings) {
  const Box b = box_of(rings);
  std::vector<double> out;
  double area = 0.5 * test::twice_area(p.outer.points, p.outer.points[0]);
  for (const auto& h : p.holes) area += 0.5 * test::twice_area(h.points, p.outer.points[0]);
  for (double a : {b.extent() / 3, b.extent() / 20, std::sqrt(area / 2000)})
    if (area / (a * a) <= 3e5) out.push_back(a);
  return out;
}

/// The sharpest corner of the rings: min(theta, 360 - theta) over the vertices, in degrees.
double sharpest_corner(const Rings& rings) {
  double best = 180.0;
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2 p = r[(i + r.size() - 1) % r.size()], v = r[i], q = r[(i + 1) % r.size()];
      const double t = std::atan2((p.x - v.x) * (q.y - v.y) - (p.y - v.y) * (q.x - v.x),
                                  (p.x - v.x) * (q.x - v.x) + (p.y - v.y) * (q.y - v.y));
      best = std::min(best, std::abs(t) * 180 / std::numbers::pi);
    }
  return best;
}

/// meshcheck judges with a tolerance of 1e-9 of the diagonal (duplicate nodes, nodes on the
/// boundary, areas to 1e-9): it can judge only inputs whose edges are much longer than that,
/// whose coordinates are finer than that (not so for a unit polygon offset by 1e9, where
/// doubles are 1.2e-7 apart) and without corners so sharp that distinct nodes on the two edges
/// come within it (the 0.01 degree needle, the 359.99 degree slit).
bool meshcheck_can_judge(const Rings& rings) {
  // (and in a reasonable time: its boundary test is O(nodes x edges), minutes for 1e5 edges)
  std::size_t vertices = 0;
  for (const auto& r : rings) vertices += r.size();
  if (vertices > 5000) return false;
  const Box b = box_of(rings);
  const double largest =
      std::max({std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax)});
  const double ulp = std::nextafter(largest, INFINITY) - largest;
  return shortest_edge(rings) > 1e-6 * b.diagonal() && 16 * ulp < 1e-10 * b.diagonal() &&
         sharpest_corner(rings) > 0.1;
}

/// An input refused by design, and the message (a substring) it must get.
struct Refusal {
  const char* input;
  const char* message;
};

/// The expected refusals of the corpus (validation or mesher), each with its message.
const Refusal kRefusals[] = {
    {"", ""},  // (none so far: every input of the corpus is meshed)
};

const Refusal* expected_refusal(const std::string& input) {
  for (const Refusal& r : kRefusals)
    if (input == r.input) return &r;
  return nullptr;
}

/// Validates and meshes one input at every size; every outcome must be a valid mesh or the
/// expected refusal. Returns the number of meshes made.
int run_input(const std::string& name, const geometry::RawPolygon& rp, Point2 shift = {0, 0},
              const std::vector<double>& only_sizes = {}) {
  const Refusal* refusal = expected_refusal(name);
  geometry::Polygon p;
  try {
    p = geometry::validate(rp).polygon;
  } catch (const geometry::InputError& e) {
    if (!refusal) {
      ADD_FAILURE() << name << ": refused by validation: " << e.what();
    } else {
      EXPECT_NE(std::string(e.what()).find(refusal->message), std::string::npos)
          << name << ": " << e.what();
    }
    return 0;
  }
  const Rings rings = rings_of(rp);
  const bool external = meshcheck_can_judge(rings);
  const std::vector<double> sizes = only_sizes.empty() ? sizes_for(p, rings) : only_sizes;
  int meshed = 0;
  for (double a : sizes) {
    char label[256];
    std::snprintf(label, sizeof label, "%s a=%.3g", name.c_str(), a);
    const Outcome o = mesh_and_check(p, a, label, external, shift);
    if (refusal) {
      EXPECT_EQ(o.kind, Outcome::refused) << label << ": " << o.text;
      EXPECT_NE(o.text.find(refusal->message), std::string::npos) << label << ": " << o.text;
    } else {
      EXPECT_EQ(o.kind, Outcome::meshed) << label << ": " << o.text;
    }
    std::printf("[corpus] %-44s %-10s %7zu quads%s%s\n", label,
                o.kind == Outcome::meshed    ? "meshed"
                : o.kind == Outcome::refused ? "refused"
                                             : "FAILED",
                o.quads, external ? ", meshcheck" : "",
                o.text.empty() ? "" : (" " + o.text).c_str());
    meshed += o.kind == Outcome::meshed;
  }
  return meshed;
}

std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(kCorpus))
    if (e.path().string().ends_with(".poly.txt")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(DegenerateCorpus, EveryFileMeshedOrRefused) {
  const auto names = corpus_files();
  ASSERT_GE(names.size(), 15u);
  int meshed = 0;
  for (const std::string& n : names) meshed += run_input(n, geometry::read_polygon(kCorpus + n));
  EXPECT_GE(meshed, 40);
}

/// A densely sampled smooth curve (300 vertices per element length, each within 1e-5° of flat)
/// at the size where the splitter's cheapest diagonal ran between two nodes of one side and cut
/// off a sliver 1e-10 across that the fill could not fill (an internal error), and at sizes
/// around it. At a = 0.0563 and 0.0113 the chords of the decomposition met earlier chords at
/// under 1° and cut off needles 4.5e-7 wide whose fills meshcheck read as inverted quads and
/// nodes in one place; such chords are now the last resort (kSliverTier), and a ray's hit is
/// tried where its clamped target is that thin.
TEST(DegenerateCorpus, DenselySampledCurveGetsNoSliverFaces) {
  const std::string name = "dense_smooth_curve.poly.txt";
  const auto raw = geometry::read_polygon(kCorpus + name);
  EXPECT_EQ(run_input(name, raw, {0, 0}, {0.0113, 0.04, 0.05630275304103699, 0.07, 0.1}), 5);
}

/// Two inputs of the robustness campaign of 2026-12-22 at the sizes where they failed: a needle
/// face of nearly collinear nodes the fill could not fill (exit 3), and a node 4.5e-11 from an
/// input vertex (meshcheck: two nodes in one place); both from chords that passed that close to
/// a node (the clearance was 1e-9 a, now 1e-6 a).
TEST(DegenerateCorpus, ChordsKeepTheirClearanceOnNearlyCollinearCoastlines) {
  for (const auto& [name, a] :
       {std::pair{"norway_resampled_fillface.poly.txt", 0.4},
        std::pair{"britain_nearcollinear_dupnodes.poly.txt", 0.022708570187449956}})
    EXPECT_EQ(run_input(name, geometry::read_polygon(kCorpus + name), {0, 0}, {a}), 1) << name;
}

/// The campaign of 2026-12-25: with boundary layers this ellipse's thin hole left a place filled
/// with two nodes 4e-10 apart (meshcheck: two nodes in one place); the layered mesh is now
/// discarded for one without layers, which meshcheck passes.
TEST(DegenerateCorpus, LayersLeavingNodesARoundingApartAreDiscarded) {
  const std::string path =
      std::string(QUADRA_TEST_SOURCE_DIR) + "/data/campaign/ellipse_thin_hole.poly.txt";
  const geometry::Polygon p = geometry::validate(geometry::read_polygon(path)).polygon;
  MeshOptions options;
  options.size = 0.043416090351643566;
  const MeshResult r = mesh_polygon(p, options);
  const auto& stages = r.times.stages;
  EXPECT_TRUE(std::any_of(stages.begin(), stages.end(),
                          [](const auto& s) { return s.first == "discarded_layered_run"; }));
  // Every quad edge at least 1e-8 of the diagonal (meshcheck's one place is 2e-9 of it).
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const Point2& q : r.mesh.nodes)
    xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x), ymin = std::min(ymin, q.y),
    ymax = std::max(ymax, q.y);
  double shortest = INFINITY;
  for (const auto& q : r.mesh.quads)
    for (int k = 0; k < 4; ++k) {
      const Point2 a = r.mesh.nodes[q[k]], b = r.mesh.nodes[q[(k + 1) % 4]];
      shortest = std::min(shortest, std::hypot(b.x - a.x, b.y - a.y));
    }
  EXPECT_GE(shortest, 1e-8 * std::hypot(xmax - xmin, ymax - ymin));
  EXPECT_EQ(mesh_quality(r.mesh).invalid, 0u);
}

/// Smallest and largest size a the mesher takes, and the sizes it refuses with their messages.
TEST(DegenerateCorpus, SizesAtTheLimits) {
  const geometry::Polygon p =
      geometry::validate(geometry::read_polygon(kCorpus + "sliver_rectangle.poly.txt")).polygon;
  // a equal to the bounding box's extent is taken; a hair above it is refused.
  EXPECT_EQ(mesh_and_check(p, 1.0, "sliver a=1", false).kind, Outcome::meshed);
  const Outcome above = mesh_and_check(p, std::nextafter(1.0, 2.0), "sliver a>1", false);
  EXPECT_EQ(above.kind, Outcome::refused);
  EXPECT_NE(above.text.find("is larger than the polygon (bounding box 1 x 0.0001)"),
            std::string::npos)
      << above.text;
  // a of the sliver's thickness and well below it.
  EXPECT_EQ(mesh_and_check(p, 1e-4, "sliver a=1e-4", false).kind, Outcome::meshed);
}

TEST(DegenerateCorpus, OffsetByOneBillionAndScaledByOneBillionth) {
  const std::vector<std::string> inputs = {
      std::string(QUADRA_TEST_DATA_DIR) + "/lshape.poly.txt",
      std::string(QUADRA_TEST_DATA_DIR) + "/floorplan.poly.txt",
      std::string(QUADRA_TEST_DATA_DIR) + "/star5.poly.txt",
      std::string(QUADRA_TEST_DATA_DIR) + "/comb10.poly.txt",
      std::string(QUADRA_TEST_DATA_DIR) + "/degenerate.poly.txt",
      std::string(QUADRA_TEST_SOURCE_DIR) + "/data/good/two_holes.poly.txt",
      kCorpus + "collinear_lshape.poly.txt",
      kCorpus + "cgal2575.poly.txt"};
  int meshed = 0;
  for (const std::string& path : inputs) {
    const std::string name = std::filesystem::path(path).filename().string();
    const Rings rings = read_rings(path);
    Rings offset = rings, scaled = rings;
    for (auto& r : offset)
      for (Point2& q : r) q = {q.x + 1e9, q.y + 1e9};
    for (auto& r : scaled)
      for (Point2& q : r) q = {q.x * 1e-9, q.y * 1e-9};
    meshed += run_input(name + "+1e9", raw(offset, name + "+1e9"), {1e9, 1e9});
    meshed += run_input(name + "*1e-9", raw(scaled, name + "*1e-9"));
  }
  EXPECT_GE(meshed, 40);
}

/// Rings of 1e5 vertices (2e4 under the sanitizers): meshed at a = 0.01 (about 1.4e5 quads,
/// 24 s in Release on a loaded 2-core machine: fill_faces dominates, the boundary faces hold
/// thousands of nodes); at a = 0.001 the time limit holds and names the stage.
TEST(DegenerateCorpus, RingsOfOneHundredThousandVertices) {
  Rings circle(1), star(1);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> r(0.95, 1.0);
  for (int i = 0; i < kBigRing; ++i) {
    const double t = 2 * std::numbers::pi * i / kBigRing;
    circle[0].push_back({std::cos(t), std::sin(t)});
    const double s = r(rng);
    star[0].push_back({s * std::cos(t), s * std::sin(t)});
  }
  EXPECT_EQ(run_input("circle" + std::to_string(kBigRing), raw(circle, "<circle>"), {}, {0.01}), 1);
  // The random star (edges of 6e-5, 1/160 of a): its chords' sub-nodes used to line up within
  // an ulp of other chords and leave unfillable slivers; chords are now well-conditioned.
  EXPECT_EQ(run_input("star" + std::to_string(kBigRing), raw(star, "<star>"), {}, {0.01}), 1);
  MeshOptions opt;
  opt.size = 0.001;
  opt.time_limit = 2.0;
  try {
    mesh_polygon(geometry::validate(raw(circle, "<circle>")).polygon, opt);
    ADD_FAILURE() << "meshed within 2 s";
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("time limit of 2 s exceeded in stage ", 0), 0u)
        << e.what();
  }
}

/// Every bundled polygon, rotated by two random angles, each also reflected, at three sizes.
/// Rotated, exact collinear runs and flat vertices (comb10, degenerate, norway, randstar200)
/// become runs within an ulp of a line: chords must not pass them at rounding distance.
TEST(DegenerateCorpus, BundledPolygonsRotatedAndReflected) {
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  int meshed = 0;
  for (const char* name : kBundled) {
    const Rings rings = read_rings(std::string(QUADRA_TEST_DATA_DIR) + "/" + name + ".poly.txt");
    for (int k = 0; k < 2; ++k) {
      const double t = angle(rng), c = std::cos(t), s = std::sin(t);
      for (bool reflect : {false, true}) {
        Rings out = rings;
        for (auto& r : out)
          for (Point2& q : r) q = {c * q.x - s * q.y, (reflect ? -1 : 1) * (s * q.x + c * q.y)};
        char label[96];
        std::snprintf(label, sizeof label, "%s rot%.4f%s", name, t, reflect ? " refl" : "");
        meshed += run_input(label, raw(out, label));
      }
    }
  }
  EXPECT_GE(meshed, 13 * 4 * 3);
}

/// CGAL Partition_2's tracker: partitions that fail on collinear runs (issue 2575) or depend on
/// the start vertex (issue 9322). Here every rotation of the vertex order, both orientations,
/// must give a valid mesh at two sizes.
TEST(DegenerateCorpus, EveryStartVertexGivesAValidMesh) {
  const char* inputs[] = {"cgal2575",         "cgal2575_reduced",   "cgal9322_cup",
                          "collinear_lshape", "nearly_collinear",   "nearly_flat_reflex",
                          "collinear_runs",   "square_with_needle", "slit_359.99deg"};
  int meshed = 0;
  for (const char* name : inputs) {
    const Rings rings = read_rings(kCorpus + name + ".poly.txt");
    ASSERT_EQ(rings.size(), 1u) << name;
    const std::size_t n = rings[0].size();
    for (std::size_t k = 0; k < n; ++k) {
      for (bool reverse : {false, true}) {
        Rings r = rings;
        std::rotate(r[0].begin(), r[0].begin() + k, r[0].end());
        if (reverse) std::reverse(r[0].begin(), r[0].end());
        const geometry::Polygon p = geometry::validate(raw(r, name)).polygon;
        const Box b = box_of(r);
        for (double a : {b.extent() / 5, b.extent() / 40}) {
          char label[128];
          std::snprintf(label, sizeof label, "%s start %zu%s a=%.3g", name, k,
                        reverse ? " reversed" : "", a);
          const Outcome o = mesh_and_check(p, a, label, false);
          EXPECT_EQ(o.kind, Outcome::meshed) << label << ": " << o.text;
          meshed += o.kind == Outcome::meshed;
        }
      }
    }
  }
  EXPECT_GE(meshed, 400);
}

}  // namespace
}  // namespace quadra::mesh
