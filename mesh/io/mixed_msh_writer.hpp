#pragma once
// Gmsh MSH 4.1 ASCII output of a MixedMesh (quads and triangles).
//
// The layout of write_msh(QuadMesh), written by the same code (write_msh_parts in
// mesh/io/msh_writer.hpp): physical names, one surface and one curve per tagged input edge, one
// node block; then the elements: the boundary lines (type 1) per curve, the quads (type 3) and
// the triangles (type 2) on the surface, each block only when not empty. Doubles
// shortest-round-trip. A mesh without triangles gives the same bytes as write_msh(QuadMesh).
#include <filesystem>
#include <ostream>

#include "mesh/mixed_mesh.hpp"

namespace quadra::mesh {

/// Writes mesh as MSH 4.1 ASCII to out.
void write_msh(std::ostream& out, const MixedMesh& mesh);

/// Writes mesh as MSH 4.1 ASCII to path atomically; throws geometry::InputError if the file
/// cannot be written (an existing file is then left untouched).
void write_msh(const std::filesystem::path& path, const MixedMesh& mesh);

}  // namespace quadra::mesh
