#pragma once
// Gmsh MSH 4.1 ASCII input: what write_msh writes, and MSH 4.1 files from Gmsh with quads and
// lines (other element types are counted, not kept).
#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>

#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// What read_msh found: the quads, nodes and boundary lines as a QuadMesh, plus counts of the
/// elements a QuadMesh cannot hold.
struct MshContents {
  /// Nodes in file order (node tags are mapped to 0-based indices in the order they appear,
  /// so a file from write_msh gives tag t -> index t - 1); 4-node quads (type 3) of dimension
  /// 2; boundary segments from 2-node lines (type 1) on curves. If the quads' signed areas sum
  /// to a negative number, every quad is reversed so the mesh is counter-clockwise. A line is
  /// oriented so that the quad using its edge lies on its left. Its ring/edge come from the
  /// curve's physical name ("edge_<i>", "hole<h>_edge_<i>", "untagged", "hole<h>_untagged");
  /// a curve without such a name gives ring 0, edge = curve entity tag - 1.
  QuadMesh mesh;
  std::size_t triangles = 0;       ///< 3-node triangles (type 2) read and dropped
  std::size_t other_elements = 0;  ///< other 2D elements (and 3D ones) read and dropped
  std::string version;             ///< the file's format version, e.g. "4.1"
};

/// Reads MSH 4.1 ASCII from in; source names the input in messages. Throws
/// geometry::InputError "source:line: what" on a malformed or unsupported file (binary, a
/// version other than 4.x, a missing section, an element referring to a missing node).
[[nodiscard]] MshContents read_msh(std::istream& in, const std::string& source);

/// Reads the MSH 4.1 ASCII file at path (see the stream overload); a file that cannot be opened
/// is an InputError too.
[[nodiscard]] MshContents read_msh(const std::filesystem::path& path);

}  // namespace quadra::mesh
