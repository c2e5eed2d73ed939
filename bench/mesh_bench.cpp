// Google Benchmark: mesh::mesh_polygon on every polygon of data/ at about 1e4 and 1e5 quads
// (a = sqrt(area / N), the rule of gmsh-anchor.csv). The polygon is read once, outside the
// timed loop; each iteration runs the whole pipeline (subdivide … smooth, export to QuadMesh).
// Counters: quads (the mesh's), and per-stage seconds of the last iteration.
//
//   build-perf/bench/mesh_bench --benchmark_filter='britain/10000'
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "mesh/quad_mesher.hpp"

namespace {

using namespace quadra;

const char* const kPolygons[] = {"britain", "comb10", "degenerate", "floorplan",      "iceland",
                                 "lshape",  "ngon11", "norway",     "randsimple1000", "randstar200",
                                 "spiral",  "square", "star5"};

void BM_MeshPolygon(benchmark::State& state, const std::string& name, double target_quads) {
  const geometry::Polygon polygon =
      geometry::load_polygon(std::string(QUADRA_DATA_DIR) + "/" + name + ".poly.txt");
  mesh::MeshOptions options;
  options.size = std::sqrt(mesh::estimate_quads(polygon, 1.0) / target_quads);
  std::size_t quads = 0;
  mesh::StageTimes times;
  for (auto _ : state) {
    mesh::MeshResult result = mesh::mesh_polygon(polygon, options);
    quads = result.mesh.quads.size();
    times = result.times;
    benchmark::DoNotOptimize(result.mesh.nodes.data());
  }
  state.counters["quads"] = double(quads);
  for (const auto& [stage, seconds] : times.stages) state.counters[stage] = seconds;
}

[[maybe_unused]] const bool kRegistered = [] {
  for (const char* name : kPolygons)
    for (double n : {1e4, 1e5}) {
      const std::string label = std::string(name) + "/" + std::to_string(std::lround(n));
      benchmark::RegisterBenchmark(label.c_str(), BM_MeshPolygon, std::string(name), n)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
    }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
