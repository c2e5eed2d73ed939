// Gmsh MSH 4.1 ASCII writer for quad + triangle meshes: the one writer of msh_writer.cpp.
#include "mesh/io/mixed_msh_writer.hpp"

#include "mesh/io/atomic_file.hpp"
#include "mesh/io/msh_writer.hpp"

namespace quadra::mesh {

void write_msh(std::ostream& out, const MixedMesh& mesh) {
  write_msh_parts(out, mesh.nodes, mesh.boundary, mesh.quads, mesh.triangles);
}

void write_msh(const std::filesystem::path& path, const MixedMesh& mesh) {
  io::write_file_atomically(path, [&](std::ostream& out) { write_msh(out, mesh); });
}

}  // namespace quadra::mesh
