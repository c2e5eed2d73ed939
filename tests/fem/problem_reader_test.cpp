#include "fem/problem_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fem/problem_support.hpp"
#include "geometry/input_error.hpp"

namespace quadra::fem {
namespace {

using test::problem_from_json;

std::string error_of(const std::string& text) {
  try {
    (void)problem_from_json(text);
  } catch (const geometry::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ProblemReader, ReadsTheIssueExample) {
  const HeatProblem p = problem_from_json(R"({
    "polygon": "floorplan.poly.txt", "element_size": 0.02, "mesh": "direct",
    "material": {"k": 1.0, "Q": 0.0},
    "boundary": [{"edges": [0], "type": "dirichlet", "T": 100},
                 {"edges": [2], "type": "convective", "h": 10, "T_inf": 20},
                 {"edges": [1, 3], "type": "neumann", "q": 0}],
    "solver": {"method": "auto", "picard_tolerance": 1e-4, "max_iterations": 100}})");
  EXPECT_EQ(p.element_size, 0.02);
  EXPECT_EQ(p.mesh, MeshMethod::Direct);
  EXPECT_EQ(p.polygon.outer.points.size(), 12u);
  ASSERT_EQ(p.conditions.size(), 3u);
  EXPECT_EQ(p.conditions[1].type, ConditionType::Convective);
  EXPECT_EQ(p.conditions[1].h.value(), 10.0);
  EXPECT_EQ(p.conditions[1].t_inf.value(), 20.0);
  EXPECT_EQ(p.conditions[1].where, "boundary[1]");
  ASSERT_EQ(p.edge_condition.size(), 1u);
  ASSERT_EQ(p.edge_condition[0].size(), 12u);
  EXPECT_EQ(p.condition_of(0, 0), &p.conditions[0]);
  EXPECT_EQ(p.condition_of(0, 3), &p.conditions[2]);
  EXPECT_EQ(p.condition_of(0, 4), nullptr) << "edges not named are insulated";
  EXPECT_FALSE(p.material.temperature_dependent());
  EXPECT_EQ(p.solver.picard_tolerance, 1e-4);
}

TEST(ProblemReader, InlinePolygonWithHoleExpressionsAndKOfT) {
  const HeatProblem p = problem_from_json(R"({
    "polygon": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[1,2],[2,2],[2,1]]],
    "element_size": 0.5, "material": {"k": {"k0": "1 + x", "k1": 0.01}, "Q": "x*y"},
    "boundary": [{"edges": "all", "type": "dirichlet", "T": "10*x"},
                 {"hole": 0, "edges": [0, 2], "type": "convective", "h": 5, "T_inf": "y"}]})");
  EXPECT_EQ(p.polygon.holes.size(), 1u);
  EXPECT_TRUE(p.material.temperature_dependent());
  EXPECT_DOUBLE_EQ(p.material.k0(2.0, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(p.material.source(2.0, 3.0), 6.0);
  EXPECT_EQ(p.condition_of(0, 3), &p.conditions[0]);
  EXPECT_EQ(p.condition_of(1, 2), &p.conditions[1]);
  EXPECT_EQ(p.condition_of(1, 1), nullptr);
  EXPECT_DOUBLE_EQ(p.conditions[0].value(0.3, 0.0), 3.0);
}

TEST(ProblemReader, EdgeNumbersAreTheFilesEvenForAClockwiseRing) {
  // Clockwise in the file: validation reverses it, the edge numbers stay the file's.
  const HeatProblem p = problem_from_json(R"({
    "polygon": [[0,0],[0,1],[1,1],[1,0]], "element_size": 0.25,
    "boundary": [{"edges": [0], "type": "dirichlet", "T": 1}]})");
  // File edge 0 runs (0,0) -> (0,1): the validated ring's edge with those end points is tagged 0.
  const auto& ring = p.polygon.outer;
  for (std::size_t i = 0; i < ring.points.size(); ++i) {
    const auto a = ring.points[i], b = ring.points[(i + 1) % ring.points.size()];
    if (ring.source_edge[i] == 0) EXPECT_TRUE(a.x == 0.0 && b.x == 0.0);
  }
}

struct BadProblem {
  const char* name;
  const char* json;
  const char* message;  ///< expected substring
};

class ProblemReaderRejects : public ::testing::TestWithParam<BadProblem> {};

TEST_P(ProblemReaderRejects, WithTheJsonPath) {
  const std::string message = error_of(GetParam().json);
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
  EXPECT_EQ(message.rfind("test.json: ", 0), 0u) << message;
}

#define SQUARE R"("polygon": [[0,0],[1,0],[1,1],[0,1]], "element_size": 0.1)"
#define DIRICHLET R"({"edges": [0], "type": "dirichlet", "T": 0})"

INSTANTIATE_TEST_SUITE_P(
    BadInputs, ProblemReaderRejects,
    ::testing::Values(
        BadProblem{"unknown_type", "{" SQUARE R"(, "boundary": [{"edges": [0], "type": "robin"}]})",
                   "boundary[0].type: unknown type \"robin\""},
        BadProblem{"missing_T",
                   "{" SQUARE R"(, "boundary": [{"edges": [0], "type": "dirichlet"}]})",
                   "boundary[0]: missing \"T\""},
        BadProblem{"missing_h",
                   "{" SQUARE
                   R"(, "boundary": [{"edges": [0], "type": "convective", "T_inf": 1}]})",
                   "boundary[0]: missing \"h\""},
        BadProblem{"edge_out_of_range",
                   "{" SQUARE R"(, "boundary": [)" DIRICHLET
                   R"(, {"edges": [1, 4], "type": "neumann", "q": 1}]})",
                   "boundary[1].edges[1]: edge 4 does not exist (the outer ring has edges 0..3)"},
        BadProblem{"negative_edge",
                   "{" SQUARE R"(, "boundary": [{"edges": [-1], "type": "dirichlet", "T": 0}]})",
                   "boundary[0].edges[0]: expected an edge index >= 0"},
        BadProblem{
            "edge_twice",
            "{" SQUARE R"(, "boundary": [)" DIRICHLET
            R"(, {"edges": [0], "type": "neumann", "q": 1}]})",
            "boundary[1].edges[0]: edge 0 of the outer ring already has a condition (boundary[0])"},
        BadProblem{"no_such_hole",
                   "{" SQUARE
                   R"(, "boundary": [{"hole": 0, "edges": [0], "type": "dirichlet", "T": 0}]})",
                   "boundary[0].hole: hole 0 does not exist (the polygon has 0 holes)"},
        BadProblem{"k_zero", "{" SQUARE R"(, "material": {"k": 0}, "boundary": [)" DIRICHLET "]}",
                   "material.k: must be > 0, found 0"},
        BadProblem{"k0_negative",
                   "{" SQUARE
                   R"(, "material": {"k": {"k0": -1, "k1": 0.1}}, "boundary": [)" DIRICHLET "]}",
                   "material.k.k0: must be > 0"},
        BadProblem{"h_negative",
                   "{" SQUARE
                   R"(, "boundary": [{"edges": [0], "type": "convective", "h": -2, "T_inf": 0}]})",
                   "boundary[0].h: must be >= 0, found -2"},
        BadProblem{"bad_expression",
                   "{" SQUARE R"(, "material": {"Q": "2*x +"}, "boundary": [)" DIRICHLET "]}",
                   "material.Q: cannot parse expression '2*x +'"},
        BadProblem{"unknown_variable",
                   "{" SQUARE R"(, "boundary": [{"edges": [0], "type": "dirichlet", "T": "t*2"}]})",
                   "boundary[0].T: cannot parse expression 't*2'"},
        BadProblem{"singular",
                   "{" SQUARE R"(, "boundary": [{"edges": "all", "type": "neumann", "q": 0}]})",
                   "boundary: no edge has a Dirichlet or convective condition"},
        BadProblem{"singular_h_zero",
                   "{" SQUARE
                   R"(, "boundary": [{"edges": [0], "type": "convective", "h": 0, "T_inf": 5}]})",
                   "the problem is singular"},
        BadProblem{"no_boundary", "{" SQUARE "}", "missing \"boundary\""},
        BadProblem{"no_size", R"({"polygon": [[0,0],[1,0],[1,1]], "boundary": []})",
                   "missing \"element_size\""},
        BadProblem{"size_negative",
                   R"({"polygon": [[0,0],[1,0],[1,1]], "element_size": -1, "boundary": []})",
                   "element_size: must be > 0, found -1"},
        BadProblem{"unknown_key", "{" SQUARE R"(, "boundry": []})",
                   "boundry: unknown key (expected one of:"},
        BadProblem{"unknown_condition_key",
                   "{" SQUARE
                   R"(, "boundary": [{"edges": [0], "type": "dirichlet", "T": 0, "h": 3}]})",
                   "boundary[0].h: unknown key"},
        BadProblem{"bad_mesh", "{" SQUARE R"(, "mesh": "delaunay", "boundary": [)" DIRICHLET "]}",
                   "mesh: expected \"direct\" or \"orthogonal\""},
        BadProblem{"bad_method",
                   "{" SQUARE R"(, "solver": {"method": "gauss"}, "boundary": [)" DIRICHLET "]}",
                   "solver.method:"},
        BadProblem{"bad_iterations",
                   "{" SQUARE R"(, "solver": {"max_iterations": 0}, "boundary": [)" DIRICHLET "]}",
                   "solver.max_iterations: expected an integer >= 1"},
        BadProblem{"bad_vertex",
                   R"({"polygon": [[0,0],[1,"a"],[1,1]], "element_size": 1, "boundary": []})",
                   "polygon[1][1]: expected a number"},
        BadProblem{"crossing_polygon",
                   R"({"polygon": [[0,0],[1,1],[1,0],[0,1]], "element_size": 0.1, "boundary": []})",
                   "cross"},
        BadProblem{"missing_file",
                   R"({"polygon": "nope.poly.txt", "element_size": 1, "boundary": []})",
                   "nope.poly.txt: cannot open"}),
    [](const auto& info) { return std::string(info.param.name); });

// Found by fuzz_problem_json (tests/fuzz/, docs/robustness.md); each was a sanitizer report or
// an escaped exception before its fix.
INSTANTIATE_TEST_SUITE_P(
    FuzzFindings, ProblemReaderRejects,
    ::testing::Values(
        // Read conditions[id] before the condition was stored (UBSan: null reference).
        BadProblem{"edge_twice_in_one_condition",
                   "{" SQUARE
                   R"(, "boundary": [{"edges": [1, 0, 1], "type": "dirichlet", "T": 0}]})",
                   "boundary[0].edges[2]: edge 1 of the outer ring is listed twice (also "
                   "boundary[0].edges[0])"}),
    [](const auto& info) { return std::string(info.param.name); });

#define WITH_ISOTHERMS(iso) "{" SQUARE R"(, "boundary": [)" DIRICHLET R"(], "isotherms": )" iso "}"

INSTANTIATE_TEST_SUITE_P(
    BadIsotherms, ProblemReaderRejects,
    ::testing::Values(
        BadProblem{"not_an_object", WITH_ISOTHERMS("[1, 2]"), "isotherms: expected an object"},
        BadProblem{"neither", WITH_ISOTHERMS("{}"),
                   "isotherms: expected exactly one of \"levels\" (a list) and \"count\""},
        BadProblem{"both", WITH_ISOTHERMS(R"({"levels": [1], "count": 3})"),
                   "isotherms: expected exactly one of"},
        BadProblem{"empty_levels", WITH_ISOTHERMS(R"({"levels": []})"),
                   "isotherms.levels: expected a non-empty array"},
        BadProblem{"level_not_number", WITH_ISOTHERMS(R"({"levels": [1, "hot"]})"),
                   "isotherms.levels[1]: expected a number, found string"},
        BadProblem{"level_twice", WITH_ISOTHERMS(R"({"levels": [1, 2, 1]})"),
                   "isotherms.levels[2]: 1 is already isotherms.levels[0]"},
        BadProblem{"count_zero", WITH_ISOTHERMS(R"({"count": 0})"),
                   "isotherms.count: expected an integer from 1 to 1000, found 0"},
        BadProblem{"count_real", WITH_ISOTHERMS(R"({"count": 2.5})"),
                   "isotherms.count: expected an integer from 1 to 1000, found 2.5"},
        BadProblem{"smooth_string", WITH_ISOTHERMS(R"({"count": 3, "smooth": "yes"})"),
                   "isotherms.smooth: expected true or false, found \"yes\""},
        BadProblem{"bad_saddle", WITH_ISOTHERMS(R"({"count": 3, "saddle": "nearest"})"),
                   "isotherms.saddle: unknown saddle rule \"nearest\" (expected decider, mean or "
                   "neighbour)"},
        BadProblem{"unknown_isotherm_key", WITH_ISOTHERMS(R"({"count": 3, "colour": "red"})"),
                   "isotherms.colour: unknown key (expected one of: levels, count, smooth, saddle, "
                   "show_mesh)"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ProblemReader, ReadsIsothermSettings) {
  const auto none = quadra::test::problem_from_json("{" SQUARE R"(, "boundary": [)" DIRICHLET "]}");
  EXPECT_FALSE(none.isotherms.has_value());
  const auto levels = quadra::test::problem_from_json(
      WITH_ISOTHERMS(R"({"levels": [30, 10.5, 20], "smooth": true, "saddle": "mean",
                         "show_mesh": true})"));
  ASSERT_TRUE(levels.isotherms.has_value());
  EXPECT_EQ(levels.isotherms->levels, (std::vector<double>{30, 10.5, 20}));
  EXPECT_EQ(levels.isotherms->count, 0);
  EXPECT_TRUE(levels.isotherms->smooth);
  EXPECT_TRUE(levels.isotherms->show_mesh);
  EXPECT_EQ(levels.isotherms->saddle, quadra::fem::SaddleRule::Mean);
  const auto count = quadra::test::problem_from_json(WITH_ISOTHERMS(R"({"count": 12})"));
  ASSERT_TRUE(count.isotherms.has_value());
  EXPECT_TRUE(count.isotherms->levels.empty());
  EXPECT_EQ(count.isotherms->count, 12);
  EXPECT_FALSE(count.isotherms->smooth);
  EXPECT_EQ(count.isotherms->saddle, quadra::fem::SaddleRule::Decider);
}

TEST(ProblemReader, SyntaxErrorsGiveFileLineAndColumn) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "problem_reader";
  std::filesystem::create_directories(dir);
  const auto file = dir / "broken.json";
  std::ofstream(file) << "{\n  \"polygon\": [[0,0],[1,0],[1,1]],\n  \"element_size\": 0.1,,\n}\n";
  try {
    (void)read_problem(file);
    FAIL() << "no error";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  file.string() + ":3:23: invalid JSON: syntax error while parsing object key"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
  }
}

TEST(ProblemReader, RelativePolygonPathIsRelativeToTheProblemFile) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "problem_reader_rel";
  std::filesystem::create_directories(dir / "shapes");
  std::ofstream(dir / "shapes" / "tri.poly.txt") << "0 0\n2 0\n0 2\n";
  std::ofstream(dir / "p.json") << R"({"polygon": "shapes/tri.poly.txt", "element_size": 0.5,
      "boundary": [{"edges": [0], "type": "dirichlet", "T": 0}]})";
  const HeatProblem p = read_problem(dir / "p.json");
  EXPECT_EQ(p.polygon.outer.points.size(), 3u);
  EXPECT_EQ(p.source, (dir / "p.json").string());
}

}  // namespace
}  // namespace quadra::fem

namespace quadra::fem {
namespace {

TEST(ProblemReader, NumberBeyondDoubleRangeIsAnInputError) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "problem_reader_overflow";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.json") << R"({"polygon": [[0,0],[1,0],[0,1]], "element_size": 1e400,
      "boundary": [{"edges": [0], "type": "dirichlet", "T": 0}]})";
  try {
    (void)read_problem(dir / "p.json");
    FAIL() << "no error";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadra::fem
