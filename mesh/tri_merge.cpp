// Triangulate-and-merge: pairs of adjacent triangles into strictly convex quads.
#include "mesh/tri_merge.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// A candidate merge: triangles t1 < t2 sharing an edge, their quad (CCW) and its cost.
struct Candidate {
  std::uint32_t t1 = 0, t2 = 0;
  std::array<std::uint32_t, 4> quad{};
  double cost = 0.0;
};

/// Every pair of adjacent triangles whose union is a mergeable quad (mergeable_quad).
std::vector<Candidate> candidates(const MixedMesh& mesh, double min_scaled_jacobian) {
  // (edge key, triangle, local edge) sorted by key: interior edges appear twice.
  struct Half {
    std::uint64_t key;
    std::uint32_t tri;
    std::uint8_t local;
  };
  const std::uint64_t n = mesh.nodes.size();
  std::vector<Half> halves;
  halves.reserve(3 * mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint8_t i = 0; i < 3; ++i) {
      const std::uint64_t a = mesh.triangles[t][i], b = mesh.triangles[t][(i + 1) % 3];
      halves.push_back({std::min(a, b) * n + std::max(a, b), t, i});
    }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return x.key != y.key ? x.key < y.key : x.tri < y.tri;
  });
  std::vector<Candidate> out;
  for (std::size_t i = 0; i + 1 < halves.size(); ++i) {
    if (halves[i].key != halves[i + 1].key) continue;
    if (i + 2 < halves.size() && halves[i + 2].key == halves[i].key) continue;  // non-manifold
    const Half& h1 = halves[i];
    const Half& h2 = halves[i + 1];
    const auto& T1 = mesh.triangles[h1.tri];
    const auto& T2 = mesh.triangles[h2.tri];
    // T1 = (u, v, p) with edge u -> v; T2 has v -> u and apex q: the quad is u, q, v, p.
    const std::uint32_t u = T1[h1.local], v = T1[(h1.local + 1) % 3], p = T1[(h1.local + 2) % 3];
    const std::uint32_t q = T2[(h2.local + 2) % 3];
    if (T2[h2.local] != v) continue;  // inconsistent orientation: not mergeable
    const std::array<std::uint32_t, 4> quad{u, q, v, p};
    std::array<geometry::Point2, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = mesh.nodes[quad[k]];
    if (!mergeable_quad(c, min_scaled_jacobian)) continue;
    out.push_back({h1.tri, h2.tri, quad, merge_cost(c)});
    ++i;
  }
  return out;
}

/// Greedy: lowest cost first (ties by triangle index), while both triangles are free.
std::vector<std::size_t> choose_greedy(const std::vector<Candidate>& cands, std::size_t ntri) {
  std::vector<std::size_t> order(cands.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return cands[x].cost < cands[y].cost; });
  std::vector<char> used(ntri, 0);
  std::vector<std::size_t> chosen;
  for (std::size_t c : order) {
    if (used[cands[c].t1] || used[cands[c].t2]) continue;
    used[cands[c].t1] = used[cands[c].t2] = 1;
    chosen.push_back(c);
  }
  return chosen;
}

/// Maximum-cardinality matching on the triangle adjacency graph, started from the greedy one:
/// Edmonds' augmenting paths (boost::edmonds_augmenting_path_finder) add quads until none can
/// be added, each path flipping the fewest greedy choices it must. Boost 1.74's
/// maximum_weighted_matching is not used: it runs for minutes or crashes on a few thousand
/// triangles (boostorg/graph#199, #223, #399; rewritten in #400, after Debian 12's Boost).
std::vector<std::size_t> choose_matching(const std::vector<Candidate>& cands, std::size_t ntri) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  if (cands.empty()) return {};
  Graph g(ntri);
  for (const Candidate& c : cands) boost::add_edge(c.t1, c.t2, g);
  const Vertex none = boost::graph_traits<Graph>::null_vertex();
  std::vector<Vertex> mate(ntri, none);
  for (std::size_t c : choose_greedy(cands, ntri))
    mate[cands[c].t1] = cands[c].t2, mate[cands[c].t2] = cands[c].t1;
  const auto index = boost::get(boost::vertex_index, g);
  boost::edmonds_augmenting_path_finder<Graph, Vertex*, decltype(index)> augment(g, mate.data(),
                                                                                 index);
  while (augment.augment_matching()) {
  }
  augment.get_current_matching(mate.data());
  // Map each matched pair back to its candidate (at most one candidate per pair).
  std::vector<std::size_t> chosen;
  for (std::size_t c = 0; c < cands.size(); ++c)
    if (mate[cands[c].t1] != none && mate[cands[c].t1] == cands[c].t2) chosen.push_back(c);
  return chosen;
}

}  // namespace

double merge_cost(const std::array<geometry::Point2, 4>& q) {
  return 90.0 * (1.0 - quad_quality(q).eta);
}

bool mergeable_quad(const std::array<geometry::Point2, 4>& q, double min_scaled_jacobian) {
  for (int k = 0; k < 4; ++k)
    if (geometry::orientation(q[k], q[(k + 1) % 4], q[(k + 2) % 4]) <= 0) return false;
  return quad_quality(q).scaled_jacobian > min_scaled_jacobian;
}

MixedMesh merge_triangles(const MixedMesh& mesh, MergeMethod method, double min_scaled_jacobian) {
  if (!(min_scaled_jacobian >= 0.0 && min_scaled_jacobian <= 1.0))
    throw std::invalid_argument("merge_triangles: min scaled Jacobian " +
                                std::to_string(min_scaled_jacobian) + " is not in [0, 1]");
  const std::vector<Candidate> cands = candidates(mesh, min_scaled_jacobian);
  const std::size_t ntri = mesh.triangles.size();
  const std::vector<std::size_t> chosen =
      method == MergeMethod::greedy ? choose_greedy(cands, ntri) : choose_matching(cands, ntri);
  MixedMesh out;
  out.nodes = mesh.nodes;
  out.boundary = mesh.boundary;
  out.quads = mesh.quads;
  std::vector<char> used(ntri, 0);
  for (std::size_t c : chosen) {
    out.quads.push_back(cands[c].quad);
    used[cands[c].t1] = used[cands[c].t2] = 1;
  }
  for (std::size_t t = 0; t < ntri; ++t)
    if (!used[t]) out.triangles.push_back(mesh.triangles[t]);
  return out;
}

MixedMesh tri_merge_mesh(const geometry::Polygon& polygon, const TriangleMeshOptions& options,
                         MergeMethod method, double min_scaled_jacobian) {
  return merge_triangles(triangulate_polygon(polygon, options), method, min_scaled_jacobian);
}

}  // namespace quadra::mesh
