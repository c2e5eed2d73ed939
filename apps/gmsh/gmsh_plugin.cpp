// The Gmsh side of `quadra bench --with-gmsh`: a module (libquadra_gmsh.so) that links Gmsh's
// C++ API, loaded by apps/gmsh_mesher.cpp only when a Gmsh run is asked for. Linked into quadra
// itself, Gmsh's 91 shared libraries cost every quadra command 0.13 s of start-up (twice,
// with the huge-pages re-exec); docs/dependencies.md.
#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "apps/gmsh/gmsh_plugin.hpp"

namespace quadra::apps {

namespace {

/// Initializes Gmsh once per process (quiet, one thread); finalized at exit.
void ensure_gmsh() {
  static const bool initialized = [] {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    std::atexit([] { gmsh::finalize(); });
    return true;
  }();
  (void)initialized;
}

/// Meshes as gmsh_mesh (apps/gmsh_mesher.hpp) documents; algorithm: Mesh.Algorithm (8 or 6);
/// allquad: Mesh.SubdivisionAlgorithm 1.
mesh::MixedMesh mesh_with_gmsh(const geometry::Polygon& polygon, double h, int algorithm,
                               bool allquad) {
  ensure_gmsh();
  gmsh::clear();
  gmsh::model::add("quadra");
  std::vector<const geometry::Ring*> rings{&polygon.outer};
  for (const auto& hole : polygon.holes) rings.push_back(&hole);
  std::unordered_map<int, std::pair<std::uint32_t, std::uint32_t> > curve_tag;  // -> (ring, edge)
  std::vector<int> loops;
  for (std::uint32_t r = 0; r < rings.size(); ++r) {
    const geometry::Ring& ring = *rings[r];
    std::vector<int> points, lines;
    for (const auto& p : ring.points) points.push_back(gmsh::model::geo::addPoint(p.x, p.y, 0, h));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const int line = gmsh::model::geo::addLine(points[i], points[(i + 1) % points.size()]);
      lines.push_back(line);
      curve_tag[line] = {r, ring.source_edge[i]};
    }
    loops.push_back(gmsh::model::geo::addCurveLoop(lines));
  }
  gmsh::model::geo::addPlaneSurface(loops);
  gmsh::model::geo::synchronize();
  // Frontal-Delaunay for quads (8), the anchor CSV's algorithm, computes its cross field by
  // closest boundary point by default, which needs Gmsh built with ANN; Debian's 4.8.4 is not,
  // and there that path segfaults (in backgroundMesh::getAngle; as we read Gmsh's source, the
  // background mesh's octree pointer is never set on that path). CrossFieldClosestPoint 0 is 8's
  // other cross field, the Laplace-propagated one, which reproduces the anchor's quad counts
  // (within 1%) and times; docs/benchmarks.md.
  gmsh::option::setNumber("Mesh.Algorithm", algorithm);
  gmsh::option::setNumber("Mesh.CrossFieldClosestPoint", 0);
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
  gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", allquad ? 1 : 0);
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::model::mesh::generate(2);

  mesh::MixedMesh out;
  std::vector<std::size_t> tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(tags, xyz, param);
  std::unordered_map<std::size_t, std::uint32_t> index;
  index.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) {
    index[tags[i]] = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.push_back({xyz[3 * i], xyz[3 * i + 1]});
  }
  double total = 0.0;  // twice the summed signed area, to orient the elements as a whole
  std::vector<int> types;
  std::vector<std::vector<std::size_t> > elem_tags, node_tags;
  gmsh::model::mesh::getElements(types, elem_tags, node_tags, 2, -1);
  for (std::size_t b = 0; b < types.size(); ++b) {
    const int k = types[b] == 3 ? 4 : types[b] == 2 ? 3 : 0;
    if (k == 0) throw std::runtime_error("gmsh_mesh: unexpected 2D element type");
    for (std::size_t e = 0; e * k < node_tags[b].size(); ++e) {
      std::array<std::uint32_t, 4> v{};
      for (int j = 0; j < k; ++j) v[j] = index.at(node_tags[b][e * k + j]);
      for (int j = 0; j < k; ++j) {
        const auto& p = out.nodes[v[j]];
        const auto& q = out.nodes[v[(j + 1) % k]];
        total += p.x * q.y - q.x * p.y;
      }
      if (k == 4)
        out.quads.push_back(v);
      else
        out.triangles.push_back({v[0], v[1], v[2]});
    }
  }
  if (total < 0.0) {
    for (auto& q : out.quads) std::reverse(q.begin(), q.end());
    for (auto& t : out.triangles) std::reverse(t.begin(), t.end());
  }
  for (const auto& [line, tag] : curve_tag) {
    std::vector<int> ltypes;
    std::vector<std::vector<std::size_t> > letags, lntags;
    gmsh::model::mesh::getElements(ltypes, letags, lntags, 1, line);
    for (std::size_t b = 0; b < ltypes.size(); ++b)
      for (std::size_t e = 0; 2 * e + 1 < lntags[b].size(); ++e)
        out.boundary.push_back(
            {index.at(lntags[b][2 * e]), index.at(lntags[b][2 * e + 1]), tag.first, tag.second});
  }
  std::sort(out.boundary.begin(), out.boundary.end(), [](const auto& x, const auto& y) {
    return std::tie(x.ring, x.edge, x.a) < std::tie(y.ring, y.edge, y.a);
  });
  gmsh::clear();
  return out;
}

}  // namespace
}  // namespace quadra::apps

extern "C" const char* quadra_gmsh_version_v2() {
  static const std::string version = [] {
    quadra::apps::ensure_gmsh();
    std::string v;
    gmsh::option::getString("General.Version", v);
    return v;
  }();
  return version.c_str();
}

extern "C" bool quadra_gmsh_mesh_v2(const quadra::geometry::Polygon* polygon, double h,
                                    int algorithm, bool allquad, quadra::mesh::MixedMesh* out,
                                    std::string* error) {
  // No exception may cross the C interface: it comes back as the message.
  try {
    *out = quadra::apps::mesh_with_gmsh(*polygon, h, algorithm, allquad);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "unknown exception in Gmsh";
  }
  return false;
}
