#pragma once
// Gmsh MSH 4.1 ASCII output of a QuadMesh (opens in Gmsh; read back by read_msh).
//
// Layout: $MeshFormat 4.1 0 8; $PhysicalNames; $Entities with one surface (entity tag 1,
// physical group 1 "domain") and one curve per input edge that carries boundary segments
// (entity tags 1..C in (ring, edge) order, physical tags 2..C+1, named "edge_<i>" on the outer
// ring and "hole<h>_edge_<i>" on hole h, 0-based file numbering; segments without a tag go to
// "untagged" / "hole<h>_untagged"); $Nodes as one block on the surface with node i of the mesh
// as tag i + 1, z = 0; $Elements: one block of 2-node lines (type 1) per curve, then the quads
// (type 3) on the surface. Element tags run 1..E. Doubles are written shortest-round-trip
// (std::to_chars), so reading the file back gives the same doubles bit for bit.
#include <array>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// Boundary edge tag of a segment that lies on no input edge (same value as Dcel's kNoTag).
inline constexpr std::uint32_t kUntaggedEdge = 0xffffffffu;

/// The physical-group name of input edge `edge` of ring `ring` (0 outer, h + 1 hole h), e.g.
/// "edge_3", "hole0_edge_2", "untagged".
[[nodiscard]] std::string msh_edge_name(std::uint32_t ring, std::uint32_t edge);

/// Writes a mesh given as parts as MSH 4.1 ASCII to out: the layout of the file comment, with
/// the triangles (type 2) as one more surface block after the quads, each element block only
/// when not empty. The one writer behind write_msh(QuadMesh) and write_msh(MixedMesh).
void write_msh_parts(std::ostream& out, std::span<const geometry::Point2> nodes,
                     std::span<const BoundarySegment> boundary,
                     std::span<const std::array<std::uint32_t, 4>> quads,
                     std::span<const std::array<std::uint32_t, 3>> triangles);

/// Writes mesh as MSH 4.1 ASCII to out (see the file comment for the layout).
void write_msh(std::ostream& out, const QuadMesh& mesh);

/// Writes mesh as MSH 4.1 ASCII to path, atomically (temporary file + rename); throws
/// geometry::InputError if the file cannot be written.
void write_msh(const std::filesystem::path& path, const QuadMesh& mesh);

}  // namespace quadra::mesh
