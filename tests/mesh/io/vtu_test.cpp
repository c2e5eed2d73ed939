// VTU: structure, counts, fields, well-formed XML.
#include "mesh/io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;

QuadMesh two_quads() {
  QuadMesh m;
  m.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  return m;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// The whitespace-separated values of the DataArray named `name`.
std::vector<std::string> array_values(const std::string& s, const std::string& name) {
  const std::size_t at = s.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = s.find('>', at) + 1;
  const std::size_t end = s.find("</DataArray>", begin);
  std::istringstream in(s.substr(begin, end - begin));
  std::vector<std::string> v;
  for (std::string t; in >> t;) v.push_back(t);
  return v;
}

TEST(Vtu, StructureCountsAndFields) {
  std::ostringstream out;
  write_vtu(out, two_quads(), {{"temperature", {1, 2, 3, 4, 5, 6.5}}}, {{"material", {7, 8}}});
  const std::string s = out.str();
  EXPECT_EQ(s.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0), 0u);
  EXPECT_NE(s.find("<Piece NumberOfPoints=\"6\" NumberOfCells=\"2\">"), std::string::npos);
  EXPECT_EQ(array_values(s, "Points").size(), 18u);
  EXPECT_EQ(array_values(s, "connectivity"),
            (std::vector<std::string>{"0", "1", "4", "3", "1", "2", "5", "4"}));
  EXPECT_EQ(array_values(s, "offsets"), (std::vector<std::string>{"4", "8"}));
  EXPECT_EQ(array_values(s, "types"), (std::vector<std::string>{"9", "9"}));
  EXPECT_EQ(array_values(s, "temperature"),
            (std::vector<std::string>{"1", "2", "3", "4", "5", "6.5"}));
  EXPECT_EQ(array_values(s, "material"), (std::vector<std::string>{"7", "8"}));
  EXPECT_LT(s.find("<PointData"), s.find("<CellData"));
  EXPECT_EQ(count(s, "<DataArray"), count(s, "</DataArray>"));
  EXPECT_EQ(count(s, "<DataArray"), 6u);
}

TEST(Vtu, WrongFieldLengthThrows) {
  std::ostringstream out;
  EXPECT_THROW(write_vtu(out, two_quads(), {{"t", {1, 2}}}), std::invalid_argument);
  EXPECT_THROW(write_vtu(out, two_quads(), {}, {{"c", {1, 2, 3}}}), std::invalid_argument);
}

TEST(Vtu, FileIsWellFormedXml) {
  const fs::path dir = fs::temp_directory_path() / "quadra_vtu_test";
  fs::create_directories(dir);
  const fs::path file = dir / "m.vtu";
  write_vtu(file, two_quads(), {{"a<b&\"c\"", {0, 0, 0, 0, 0, 0}}});
  ASSERT_TRUE(fs::exists(file));
  const std::string cmd = std::string(QUADRA_PYTHON3) +
                          " -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1])"
                          ".getroot(); p = r.find('UnstructuredGrid/Piece'); "
                          "sys.exit(0 if p.get('NumberOfCells') == '2' else 1)\" '" +
                          file.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadra::mesh
