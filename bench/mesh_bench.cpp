// Google Benchmark: mesh::mesh_polygon on every polygon of data/ at about 1e4 and 1e5 quads
// (a = sqrt(area / N), the rule of gmsh-anchor.csv). The polygon is read once, outside the
// timed loop; each iteration runs the whole pipeline (subdivide … smooth, export to QuadMesh).
// Counters: quads (the mesh's), and per-stage seconds of the last iteration. The square also at
// 1e6 quads (issue 3's throughput goal). smooth/NAME/N times the smoothing stage alone on a copy
// of the same unsmoothed mesh (process CPU time, so the load of a shared machine counts less).
//
//   build-perf/bench/mesh_bench --benchmark_filter='britain/10000'
//   build-perf/bench/mesh_bench --benchmark_filter='smooth/britain/100000'
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/smoothing.hpp"

namespace {

using namespace quadra;

const char* const kPolygons[] = {"britain", "comb10", "degenerate", "floorplan",      "iceland",
                                 "lshape",  "ngon11", "norway",     "randsimple1000", "randstar200",
                                 "spiral",  "square", "star5"};

/// The polygon of data/ and the options for about target_quads quads.
std::pair<geometry::Polygon, mesh::MeshOptions> setup(const std::string& name,
                                                      double target_quads) {
  geometry::Polygon polygon =
      geometry::load_polygon(std::string(QUADRA_DATA_DIR) + "/" + name + ".poly.txt");
  mesh::MeshOptions options;
  options.size = std::sqrt(mesh::estimate_quads(polygon, 1.0) / target_quads);
  return {std::move(polygon), options};
}

void BM_MeshPolygon(benchmark::State& state, const std::string& name, double target_quads) {
  const auto [polygon, options] = setup(name, target_quads);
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

void BM_Smooth(benchmark::State& state, const std::string& name, double target_quads) {
  auto [polygon, options] = setup(name, target_quads);
  options.smooth = false;
  const mesh::Dcel unsmoothed = mesh::mesh_polygon_dcel(polygon, options);
  for (auto _ : state) {
    state.PauseTiming();
    mesh::Dcel dcel = unsmoothed;
    state.ResumeTiming();
    mesh::smooth(dcel, mesh::MeshOptions{}.smoothing_iterations);
    benchmark::DoNotOptimize(dcel.point(mesh::NodeId{0}));
  }
  state.counters["nodes"] = double(unsmoothed.num_nodes());
}

void add(const std::string& label, void (*fn)(benchmark::State&, const std::string&, double),
         const std::string& name, double n) {
  benchmark::RegisterBenchmark(label.c_str(), fn, name, n)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
}

[[maybe_unused]] const bool kRegistered = [] {
  for (const char* name : kPolygons)
    for (double n : {1e4, 1e5}) {
      const std::string label = std::string(name) + "/" + std::to_string(std::lround(n));
      add(label, BM_MeshPolygon, name, n);
      add("smooth/" + label, BM_Smooth, name, n);
    }
  add("square/1000000", BM_MeshPolygon, "square", 1e6);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
