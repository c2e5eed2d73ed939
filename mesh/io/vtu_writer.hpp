#pragma once
// VTK XML UnstructuredGrid (.vtu, ASCII) output of a QuadMesh, with optional scalar fields
// (opens in ParaView; the FEM adds the temperature as a point field).
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// Named scalar fields: name -> one value per node (point data) or per quad (cell data).
using VtuFields = std::map<std::string, std::vector<double>>;

/// Writes mesh as an ASCII VTK XML UnstructuredGrid to out: N points (x, y, 0), M VTK_QUAD (9)
/// cells in the mesh's node order, then the point fields (each N values) and cell fields (each
/// M values) as Float64 arrays. Doubles are shortest round-trip. Throws std::invalid_argument if
/// a field has the wrong length.
void write_vtu(std::ostream& out, const QuadMesh& mesh, const VtuFields& point_fields = {},
               const VtuFields& cell_fields = {});

/// Writes the .vtu file at path atomically (temporary file + rename); see the stream overload.
/// Throws geometry::InputError if the file cannot be written.
void write_vtu(const std::filesystem::path& path, const QuadMesh& mesh,
               const VtuFields& point_fields = {}, const VtuFields& cell_fields = {});

}  // namespace quadra::mesh
