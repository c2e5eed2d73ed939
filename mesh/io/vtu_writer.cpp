// VTK XML UnstructuredGrid ASCII writer.
#include "mesh/io/vtu_writer.hpp"

#include <charconv>
#include <stdexcept>

#include "mesh/io/atomic_file.hpp"

namespace quadra::mesh {
namespace {

void put(std::ostream& out, double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, res.ptr - buf);
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

void fields(std::ostream& out, const char* section, const VtuFields& f, std::size_t n) {
  if (f.empty()) return;
  out << "      <" << section << " Scalars=\"" << xml_escape(f.begin()->first) << "\">\n";
  for (const auto& [name, values] : f) {
    if (values.size() != n)
      throw std::invalid_argument("write_vtu: " + std::string(section) + " field '" + name +
                                  "' has " + std::to_string(values.size()) + " values, expected " +
                                  std::to_string(n));
    out << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(name)
        << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) {
      out << (i % 8 == 0 ? "          " : " ");
      put(out, values[i]);
      if (i % 8 == 7 || i + 1 == n) out << "\n";
    }
    out << "        </DataArray>\n";
  }
  out << "      </" << section << ">\n";
}

}  // namespace

void write_vtu(std::ostream& out, const QuadMesh& mesh, const VtuFields& point_fields,
               const VtuFields& cell_fields) {
  const std::size_t n = mesh.nodes.size(), m = mesh.quads.size();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m << "\">\n";
  fields(out, "PointData", point_fields, n);
  fields(out, "CellData", cell_fields, m);
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (const auto& p : mesh.nodes) {
    out << "          ";
    put(out, p.x);
    out << " ";
    put(out, p.y);
    out << " 0\n";
  }
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& q : mesh.quads) {
    for (std::uint32_t v : q)
      if (v >= n) throw std::invalid_argument("write_vtu: a quad refers to a missing node");
    out << "          " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < m; ++i)
    out << (i % 16 == 0 ? "          " : " ") << 4 * (i + 1)
        << (i % 16 == 15 || i + 1 == m ? "\n" : "");
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < m; ++i)
    out << (i % 32 == 0 ? "          " : " ") << 9 << (i % 32 == 31 || i + 1 == m ? "\n" : "");
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void write_vtu(const std::filesystem::path& path, const QuadMesh& mesh,
               const VtuFields& point_fields, const VtuFields& cell_fields) {
  io::write_file_atomically(
      path, [&](std::ostream& out) { write_vtu(out, mesh, point_fields, cell_fields); });
}

}  // namespace quadra::mesh
