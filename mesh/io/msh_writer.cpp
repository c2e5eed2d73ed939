// Gmsh MSH 4.1 ASCII writer.
#include "mesh/io/msh_writer.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mesh/io/atomic_file.hpp"

namespace quadra::mesh {
namespace {

// Shortest representation that reads back to the same double.
std::string fmt(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(const geometry::Point2& p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  [[nodiscard]] std::string str() const {
    if (x0 > x1) return "0 0 0 0 0 0";
    return fmt(x0) + " " + fmt(y0) + " 0 " + fmt(x1) + " " + fmt(y1) + " 0";
  }
};

// nodes[i], or std::out_of_range as vector::at gives (a boundary segment with a missing node).
const geometry::Point2& at(std::span<const geometry::Point2> nodes, std::size_t i) {
  if (i >= nodes.size())
    throw std::out_of_range("write_msh: a boundary segment refers to node " + std::to_string(i) +
                            " of " + std::to_string(nodes.size()));
  return nodes[i];
}

}  // namespace

std::string msh_edge_name(std::uint32_t ring, std::uint32_t edge) {
  std::string prefix = ring == 0 ? "" : "hole" + std::to_string(ring - 1) + "_";
  if (edge == kUntaggedEdge) return prefix + "untagged";
  return prefix + "edge_" + std::to_string(edge);
}

void write_msh_parts(std::ostream& out, std::span<const geometry::Point2> nodes,
                     std::span<const BoundarySegment> boundary,
                     std::span<const std::array<std::uint32_t, 4>> quads,
                     std::span<const std::array<std::uint32_t, 3>> triangles) {
  // Curves: one per (ring, edge) that carries segments.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> curves;
  for (std::size_t i = 0; i < boundary.size(); ++i)
    curves[{boundary[i].ring, boundary[i].edge}].push_back(i);

  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

  out << "$PhysicalNames\n" << curves.size() + 1 << "\n";
  {
    int phys = 2;
    for (const auto& [key, segs] : curves)
      out << "1 " << phys++ << " \"" << msh_edge_name(key.first, key.second) << "\"\n";
    out << "2 1 \"domain\"\n";
  }
  out << "$EndPhysicalNames\n";

  Box all;
  for (const auto& p : nodes) all.add(p);
  out << "$Entities\n0 " << curves.size() << " 1 0\n";
  {
    int tag = 1;
    for (const auto& [key, segs] : curves) {
      Box b;
      for (std::size_t s : segs) {
        b.add(at(nodes, boundary[s].a));
        b.add(at(nodes, boundary[s].b));
      }
      out << tag << " " << b.str() << " 1 " << tag + 1 << " 0\n";
      ++tag;
    }
    out << "1 " << all.str() << " 1 1 " << curves.size();
    for (std::size_t c = 1; c <= curves.size(); ++c) out << " " << c;
    out << "\n";
  }
  out << "$EndEntities\n";

  const std::size_t n = nodes.size();
  out << "$Nodes\n";
  if (n == 0) {
    out << "0 0 0 0\n";
  } else {
    out << "1 " << n << " 1 " << n << "\n2 1 0 " << n << "\n";
    for (std::size_t i = 1; i <= n; ++i) out << i << "\n";
    for (const auto& p : nodes) out << fmt(p.x) << " " << fmt(p.y) << " 0\n";
  }
  out << "$EndNodes\n";

  const std::size_t ne = boundary.size() + quads.size() + triangles.size();
  const std::size_t nblocks = curves.size() + (quads.empty() ? 0 : 1) + (triangles.empty() ? 0 : 1);
  out << "$Elements\n" << nblocks << " " << ne << " " << (ne ? 1 : 0) << " " << ne << "\n";
  std::size_t etag = 1;
  {
    int tag = 1;
    for (const auto& [key, segs] : curves) {
      out << "1 " << tag++ << " 1 " << segs.size() << "\n";
      for (std::size_t s : segs)
        out << etag++ << " " << boundary[s].a + 1 << " " << boundary[s].b + 1 << "\n";
    }
  }
  if (!quads.empty()) {
    out << "2 1 3 " << quads.size() << "\n";
    for (const auto& q : quads)
      out << etag++ << " " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1
          << "\n";
  }
  if (!triangles.empty()) {
    out << "2 1 2 " << triangles.size() << "\n";
    for (const auto& t : triangles)
      out << etag++ << " " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  out << "$EndElements\n";
}

void write_msh(std::ostream& out, const QuadMesh& mesh) {
  write_msh_parts(out, mesh.nodes, mesh.boundary, mesh.quads, {});
}

void write_msh(const std::filesystem::path& path, const QuadMesh& mesh) {
  io::write_file_atomically(path, [&](std::ostream& out) { write_msh(out, mesh); });
}

}  // namespace quadra::mesh
