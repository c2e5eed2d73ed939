// Quadra Studio's API in-process (apps/studio_api.cpp) and its isolation (apps/isolated_call.cpp):
// every endpoint, every error path, the limits.
#include "apps/studio_api.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "apps/isolated_call.hpp"

namespace quadra::apps {
namespace {

using nlohmann::json;

const char* kLshape = R"("polygon": [[0,0],[1,0],[1,0.5],[0.5,0.5],[0.5,1],[0,1]])";

json body_of(const StudioResponse& r) { return json::parse(r.body); }

TEST(StudioApi, CheckAcceptsAValidPolygonWithAHole) {
  const auto r =
      api_check(R"({"polygon": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[1,2],[2,2],[2,1]]]})");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = body_of(r);
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["rings"], 2);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 15.0);
}

TEST(StudioApi, CheckNamesTheCrossingEdges) {
  const auto r = api_check(R"({"polygon": [[0,0],[1,1],[1,0],[0,1]]})");
  EXPECT_EQ(r.status, 422);
  const json j = body_of(r);
  EXPECT_NE(j["error"].get<std::string>().find("edge 0 crosses edge 2"), std::string::npos)
      << r.body;
  EXPECT_EQ(j["edges"], json::parse(R"([{"ring":0,"edge":0},{"ring":0,"edge":2}])"));
}

TEST(StudioApi, CheckNamesAHoleEdgeWithItsRing) {
  const auto r =
      api_check(R"({"polygon": [[0,0],[4,0],[4,4],[0,4]], "holes": [[[1,1],[5,2],[2,2]]]})");
  EXPECT_EQ(r.status, 422);
  bool hole_edge = false;
  const json j = body_of(r);
  for (const json& e : j["edges"]) hole_edge = hole_edge || e["ring"] == 1;
  EXPECT_TRUE(hole_edge) << r.body;
}

TEST(StudioApi, MeshReturnsNodesQuadsBoundaryAndQuality) {
  const auto r = api_mesh(std::string("{") + kLshape + R"(, "element_size": 0.05})", {});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = body_of(r);
  EXPECT_EQ(j["quads"].size(), 300u);
  EXPECT_EQ(j["quality"]["quads"], 300);
  EXPECT_EQ(j["quality"]["triangles"], 0);
  EXPECT_EQ(j["quality"]["sj_min"], 1.0);
  EXPECT_EQ(j["nodes"].size(), j["quality"]["nodes"].get<std::size_t>());
  for (const json& q : j["quads"]) {
    ASSERT_EQ(q.size(), 4u);
    for (const json& i : q) EXPECT_LT(i.get<std::size_t>(), j["nodes"].size());
  }
  EXPECT_EQ(j["boundary"].size(), 80u);  // perimeter 4 / 0.05
  EXPECT_TRUE(j["seconds"].is_number());
}

TEST(StudioApi, MeshHonoursWeights) {
  const std::string star =
      R"("polygon": [[0.5,0.95],[0.38,0.59],[0,0.59],[0.31,0.36],[0.19,0],[0.5,0.22],[0.81,0],[0.69,0.36],[1,0.59],[0.62,0.59]], "element_size": 0.05)";
  const auto a = api_mesh("{" + star + "}", {});
  const auto b = api_mesh("{" + star + R"(, "weights": [0, 1, 0, 0]})", {});
  ASSERT_EQ(a.status, 200);
  ASSERT_EQ(b.status, 200);
  EXPECT_NE(body_of(a)["quads"], body_of(b)["quads"]);
}

TEST(StudioApi, RefusesBadRequestsWith4xx) {
  const StudioLimits limits;
  EXPECT_EQ(api_mesh("not json", limits).status, 400);
  EXPECT_EQ(api_mesh("[1, 2]", limits).status, 400);
  EXPECT_EQ(api_mesh(R"({"element_size": 0.1})", limits).status, 422);
  EXPECT_EQ(api_mesh(std::string("{") + kLshape + "}", limits).status, 422);
  EXPECT_EQ(api_mesh(std::string("{") + kLshape + R"(, "element_size": -1})", limits).status, 422);
  EXPECT_EQ(
      api_mesh(std::string("{") + kLshape + R"(, "element_size": 0.1, "weights": [1]})", limits)
          .status,
      422);
  EXPECT_EQ(api_mesh(R"({"polygon": [[0,0],[1,"x"],[0,1]], "element_size": 0.1})", limits).status,
            422);
  EXPECT_EQ(
      api_export("stl", std::string("{") + kLshape + R"(, "element_size": 0.1})", limits).status,
      404);
}

TEST(StudioApi, ElementLimitIsCheckedBeforeMeshing) {
  StudioLimits limits;
  limits.max_elements = 1000;
  const auto r = api_mesh(std::string("{") + kLshape + R"(, "element_size": 0.01})", limits);
  EXPECT_EQ(r.status, 422);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("above this server's limit of 1000"),
            std::string::npos)
      << r.body;
  EXPECT_EQ(api_mesh(std::string("{") + kLshape + R"(, "element_size": 0.05})", limits).status,
            200);
}

TEST(StudioApi, SolveReturnsTemperatureSummaryAndIsotherms) {
  const auto r = api_solve(std::string("{") + kLshape + R"(, "element_size": 0.05,
      "boundary": [{"edges": [0], "type": "dirichlet", "T": 100},
                   {"edges": [2], "type": "convective", "h": 10, "T_inf": 20}],
      "isotherms": {"count": 5}})",
                           {});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = body_of(r);
  EXPECT_EQ(j["temperature"].size(), j["nodes"].size());
  EXPECT_EQ(j["summary"]["T_max"], 100.0);
  EXPECT_LT(j["summary"]["heat_balance"]["relative"].get<double>(), 1e-8);
  ASSERT_GE(j["isotherms"].size(), 5u);
  for (const json& line : j["isotherms"]) {
    EXPECT_GT(line["level"].get<double>(), j["summary"]["T_min"].get<double>());
    EXPECT_LT(line["level"].get<double>(), 100.0);
    EXPECT_GE(line["points"].size(), 2u);
  }
}

TEST(StudioApi, SolveRefusesAPolygonPathAndBadProblems) {
  const StudioLimits limits;
  const auto path =
      api_solve(R"({"polygon": "/etc/passwd", "element_size": 1, "boundary": []})", limits);
  EXPECT_EQ(path.status, 422);
  EXPECT_NE(body_of(path)["error"].get<std::string>().find("inline"), std::string::npos);
  const auto bad = api_solve(std::string("{") + kLshape + R"(, "element_size": 0.1,
      "boundary": [{"edges": [9], "type": "dirichlet", "T": 1}]})",
                             limits);
  EXPECT_EQ(bad.status, 422);
  EXPECT_NE(body_of(bad)["error"].get<std::string>().find("boundary[0].edges[0]"),
            std::string::npos);
}

TEST(StudioApi, ExportsEveryFormat) {
  const std::string req = std::string("{") + kLshape + R"(, "element_size": 0.1})";
  EXPECT_NE(api_export("msh", req, {}).body.find("$MeshFormat\n4.1"), std::string::npos);
  EXPECT_NE(api_export("vtu", req, {}).body.find("<UnstructuredGrid>"), std::string::npos);
  EXPECT_NE(api_export("svg", req, {}).body.find("<svg"), std::string::npos);
  const auto png = api_export("png", req, {});
  EXPECT_EQ(png.content_type, "image/png");
  EXPECT_EQ(png.body.substr(1, 3), "PNG");
  const auto solution =
      api_export("solution.vtu", std::string("{") + kLshape + R"(, "element_size": 0.1,
      "boundary": [{"edges": [0], "type": "dirichlet", "T": 1}]})",
                 {});
  EXPECT_NE(solution.body.find("Name=\"T\""), std::string::npos);
}

TEST(StudioApi, SamplesListTheBundledPolygons) {
  const auto r = api_samples(QUADRA_TEST_DATA_DIR);
  ASSERT_EQ(r.status, 200);
  const json j = body_of(r);
  bool lshape = false;
  for (const json& s : j) lshape = lshape || (s["name"] == "lshape" && s["polygon"].size() == 6);
  EXPECT_TRUE(lshape) << r.body.substr(0, 200);
  EXPECT_EQ(body_of(api_samples("/nonexistent")).size(), 0u);
}

TEST(IsolatedCall, ReturnsTheChildsAnswer) {
  const auto r = call_isolated(
      [] {
        return StudioResponse{201, std::string(100000, 'x'), "text/plain"};
      },
      10);
  EXPECT_EQ(r.status, 201);
  EXPECT_EQ(r.body.size(), 100000u);
  EXPECT_EQ(r.content_type, "text/plain");
}

TEST(IsolatedCall, StopsAComputationThatTakesTooLong) {
  const auto r = call_isolated(
      [] {
        ::sleep(30);
        return StudioResponse{};
      },
      0.5);
  EXPECT_EQ(r.status, 503);
  EXPECT_NE(r.body.find("longer than this server's limit"), std::string::npos);
}

TEST(IsolatedCall, SurvivesACrash) {
  const auto r = call_isolated(
      []() -> StudioResponse {
        ::raise(SIGSEGV);
        return {};
      },
      10);
  EXPECT_EQ(r.status, 500);
  EXPECT_NE(r.body.find("killed by signal"), std::string::npos) << r.body;
}

TEST(RunInChild, ReportsTheBytesATimeoutADeathAndAnEscapedException) {
  auto c = run_in_child([] { return std::string("figures\0and more", 16); }, 10);
  EXPECT_EQ(c.kind, ChildOutcome::Kind::finished);
  EXPECT_EQ(c.payload, std::string("figures\0and more", 16));
  c = run_in_child(
      [] {
        ::sleep(30);
        return std::string("late");
      },
      0.3);
  EXPECT_EQ(c.kind, ChildOutcome::Kind::timed_out);
  EXPECT_EQ(c.payload, "");
  // SIGKILL, not SIGSEGV: under AddressSanitizer a segfault is caught and turned into an abort.
  c = run_in_child(
      []() -> std::string {
        ::raise(SIGKILL);
        return "never";
      },
      10);
  EXPECT_EQ(c.kind, ChildOutcome::Kind::died);
  EXPECT_EQ(c.how, "was killed by signal " + std::to_string(SIGKILL));
  c = run_in_child([]() -> std::string { throw std::runtime_error("boom"); }, 10);
  EXPECT_EQ(c.kind, ChildOutcome::Kind::died);
  EXPECT_EQ(c.how, "exited with status 1");
}

}  // namespace
}  // namespace quadra::apps
