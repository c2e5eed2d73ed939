// Determinism: the same input gives bit-identical meshes across runs and when meshed on several
// threads at once (no hidden shared state: the time limit is per thread, caches are local).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

struct Job {
  const char* polygon;
  double size;
};

const Job kJobs[] = {
    {"norway", 0.01}, {"star5", 0.02}, {"randsimple1000", 0.01}, {"floorplan", 0.03}};

QuadMesh run(const Job& job, double time_limit = 0.0) {
  MeshOptions opt;
  opt.size = job.size;
  opt.time_limit = time_limit;
  return mesh_polygon(geometry::load_polygon(std::string(QUADRA_TEST_DATA_DIR) + "/" + job.polygon +
                                             ".poly.txt"),
                      opt)
      .mesh;
}

std::string msh_bytes(const QuadMesh& m, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("quadra_det_" + name + ".msh");
  write_msh(path, m);
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_identical(const QuadMesh& a, const QuadMesh& b, const std::string& what) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << what;
  ASSERT_EQ(a.quads, b.quads) << what;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_EQ(a.nodes[i], b.nodes[i]) << what << " node " << i;  // bit for bit (==, no tolerance)
  }
  ASSERT_EQ(a.boundary.size(), b.boundary.size()) << what;
}

TEST(Determinism, SameMeshAcrossRunsAndThreads) {
  std::vector<QuadMesh> reference;
  for (const Job& j : kJobs) reference.push_back(run(j));
  // Second run, same thread: identical, and the MSH files byte for byte.
  for (std::size_t k = 0; k < std::size(kJobs); ++k) {
    const QuadMesh again = run(kJobs[k]);
    expect_identical(reference[k], again, kJobs[k].polygon);
    EXPECT_EQ(msh_bytes(reference[k], "a"), msh_bytes(again, "b")) << kJobs[k].polygon;
  }
  // All jobs twice at once on 8 threads (with and without a time limit): identical.
  std::vector<QuadMesh> parallel(2 * std::size(kJobs));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < parallel.size(); ++t)
    pool.emplace_back(
        [&, t] { parallel[t] = run(kJobs[t % std::size(kJobs)], t % 2 ? 600.0 : 0.0); });
  for (auto& th : pool) th.join();
  for (std::size_t t = 0; t < parallel.size(); ++t)
    expect_identical(
        reference[t % std::size(kJobs)], parallel[t],
        std::string(kJobs[t % std::size(kJobs)].polygon) + " thread " + std::to_string(t));
}

// Smoothing visits one colour's nodes on several threads (mesh/smoothing.cpp), and the fill
// plans batches of 256 faces on them (fill_all_faces): the mesh must not depend on how many.
// Sizes give 7e3-1.2e4 quads, so colours and batches are big enough to be shared.
TEST(Determinism, SameMeshForAnyThreadCount) {
  const std::pair<std::string, double> inputs[] = {
      {std::string(QUADRA_TEST_DATA_DIR) + "/iceland.poly.txt", 0.006},
      {std::string(QUADRA_TEST_DATA_DIR) + "/spiral.poly.txt", 0.0053},
      {std::string(QUADRA_TEST_SOURCE_DIR) + "/data/good/two_holes.poly.txt", 0.04}};
  for (const auto& [path, size] : inputs) {
    const geometry::Polygon polygon = geometry::load_polygon(path);
    std::vector<QuadMesh> meshes;
    for (int threads : {1, 2, 3}) {
      MeshOptions opt;
      opt.size = size;
      opt.threads = threads;
      meshes.push_back(mesh_polygon(polygon, opt).mesh);
    }
    ASSERT_GT(meshes[0].quads.size(), 5000u) << path;
    for (std::size_t k = 1; k < meshes.size(); ++k) {
      expect_identical(meshes[0], meshes[k], path + " threads " + std::to_string(k + 1));
      EXPECT_EQ(msh_bytes(meshes[0], "t1"), msh_bytes(meshes[k], "tn")) << path;
    }
  }
}

TEST(Determinism, NegativeThreadCountIsRefused) {
  MeshOptions opt;
  opt.size = 0.05;
  opt.threads = -1;
  EXPECT_THROW(
      mesh_polygon(geometry::load_polygon(std::string(QUADRA_TEST_DATA_DIR) + "/square.poly.txt"),
                   opt),
      geometry::InputError);
}

}  // namespace
}  // namespace quadra::mesh
