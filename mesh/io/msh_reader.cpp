// Gmsh MSH 4.1 ASCII reader.
#include "mesh/io/msh_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/input_error.hpp"
#include "mesh/io/msh_writer.hpp"

namespace quadra::mesh {
namespace {

using geometry::InputError;

// Whitespace tokens with their line numbers; quoted strings ("a b") are one token.
class Tokens {
 public:
  Tokens(std::istream& in, std::string source) : source_(std::move(source)) {
    std::string line;
    while (std::getline(in, line)) lines_.push_back(std::move(line));
    if (in.bad()) fail("read error");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line_ + 1) + ": " + what);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line + 1) + ": " + what);
  }

  /// Next whole line (trimmed), moving past any partly read line.
  bool next_line(std::string& out) {
    if (pos_ != 0) {
      ++line_;
      pos_ = 0;
    }
    if (line_ >= lines_.size()) return false;
    out = trim(lines_[line_]);
    ++line_;
    return true;
  }

  std::string_view token(const char* what) {
    for (;;) {
      if (line_ >= lines_.size()) fail(std::string("unexpected end of file, expected ") + what);
      const std::string& l = lines_[line_];
      while (pos_ < l.size() && is_space(l[pos_])) ++pos_;
      if (pos_ >= l.size()) {
        ++line_;
        pos_ = 0;
        continue;
      }
      std::size_t start = pos_;
      if (l[pos_] == '"') {
        std::size_t end = l.find('"', pos_ + 1);
        if (end == std::string::npos) fail("unterminated string");
        pos_ = end + 1;
        return std::string_view(l).substr(start + 1, end - start - 1);
      }
      while (pos_ < l.size() && !is_space(l[pos_])) ++pos_;
      std::string_view t = std::string_view(l).substr(start, pos_ - start);
      if (t.front() == '$')
        fail(std::string("unexpected ") + std::string(t) + ", expected " + what);
      return t;
    }
  }

  template <class T>
  T number(const char* what) {
    std::string_view t = token(what);
    T v{};
    auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size())
      fail(std::string("expected ") + what + ", found '" + std::string(t) + "'");
    return v;
  }
  double real(const char* what) { return number<double>(what); }
  std::int64_t integer(const char* what) { return number<std::int64_t>(what); }
  std::size_t count(const char* what) {
    std::int64_t v = integer(what);
    if (v < 0) fail(std::string("negative ") + what);
    return std::size_t(v);
  }

  /// Expects the section end marker on the next non-empty line.
  void expect_end(const std::string& end) {
    std::string l;
    while (next_line(l))
      if (!l.empty()) {
        if (l != end) fail_at(line_ - 1, "expected " + end + ", found '" + l + "'");
        return;
      }
    fail("unexpected end of file, expected " + end);
  }
  /// Skips to the line after `end`.
  void skip_to(const std::string& end) {
    std::string l;
    while (next_line(l))
      if (l == end) return;
    fail("unexpected end of file, expected " + end);
  }
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  static std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && is_space(s[a])) ++a;
    while (b > a && is_space(s[b - 1])) --b;
    return s.substr(a, b - a);
  }
  std::string source_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0;  // current line (0-based)
  std::size_t pos_ = 0;   // position within it
};

// Parses "edge_<i>", "hole<h>_edge_<i>", "untagged", "hole<h>_untagged".
bool parse_edge_name(std::string_view name, std::uint32_t& ring, std::uint32_t& edge) {
  auto num = [](std::string_view s, std::uint32_t& v) {
    if (s.empty()) return false;
    auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
  };
  ring = 0;
  if (name.starts_with("hole")) {
    std::size_t us = name.find('_');
    std::uint32_t h = 0;
    if (us == std::string_view::npos || !num(name.substr(4, us - 4), h)) return false;
    ring = h + 1;
    name = name.substr(us + 1);
  }
  if (name == "untagged") {
    edge = kUntaggedEdge;
    return true;
  }
  return name.starts_with("edge_") && num(name.substr(5), edge);
}

int element_nodes(int type) {
  switch (type) {
    case 1:
      return 2;  // line
    case 2:
      return 3;  // triangle
    case 3:
      return 4;  // quad
    case 4:
      return 4;  // tetrahedron
    case 5:
      return 8;  // hexahedron
    case 6:
      return 6;  // prism
    case 7:
      return 5;  // pyramid
    case 8:
      return 3;  // 3-node line
    case 9:
      return 6;  // 6-node triangle
    case 10:
      return 9;  // 9-node quad
    case 11:
      return 10;  // 10-node tetrahedron
    case 15:
      return 1;  // point
    case 16:
      return 8;  // 8-node quad
    case 21:
      return 10;  // 10-node triangle
    default:
      return -1;
  }
}

}  // namespace

MshContents read_msh(std::istream& in, const std::string& source) {
  Tokens tk(in, source);
  MshContents out;
  std::map<std::int64_t, std::string> curve_phys_names;          // physical tag (dim 1) -> name
  std::map<std::int64_t, std::vector<std::int64_t>> curve_phys;  // curve entity -> physicals
  std::unordered_map<std::int64_t, std::uint32_t> node_index;
  bool have_format = false, have_nodes = false, have_elements = false;
  struct Line {
    std::int64_t curve, a, b;
    std::size_t line;
  };
  std::vector<Line> lines;
  std::vector<std::size_t> quad_lines;

  std::string l;
  while (tk.next_line(l)) {
    if (l.empty()) continue;
    if (l == "$MeshFormat") {
      std::size_t at = tk.line();
      std::string version(tk.token("version"));
      std::int64_t file_type = tk.integer("file type");
      tk.integer("data size");
      if (file_type != 0) tk.fail_at(at, "binary MSH is not supported; write ASCII");
      if (!version.starts_with("4"))
        tk.fail_at(at, "MSH version " + version + " is not supported (need 4.1)");
      out.version = version;
      have_format = true;
      tk.skip_to("$EndMeshFormat");
    } else if (!have_format && l.starts_with("$")) {
      tk.fail_at(tk.line() - 1, "expected $MeshFormat first, found " + l);
    } else if (l == "$PhysicalNames") {
      std::size_t n = tk.count("number of physical names");
      for (std::size_t i = 0; i < n; ++i) {
        std::int64_t dim = tk.integer("physical dimension");
        std::int64_t tag = tk.integer("physical tag");
        std::string name(tk.token("physical name"));
        if (dim == 1) curve_phys_names[tag] = name;
      }
      tk.expect_end("$EndPhysicalNames");
    } else if (l == "$Entities") {
      std::size_t np = tk.count("number of points"), nc = tk.count("number of curves");
      std::size_t ns = tk.count("number of surfaces"), nv = tk.count("number of volumes");
      for (std::size_t i = 0; i < np; ++i) {
        tk.integer("point tag");
        for (int k = 0; k < 3; ++k) tk.real("point coordinate");
        std::size_t nph = tk.count("number of physical tags");
        for (std::size_t k = 0; k < nph; ++k) tk.integer("physical tag");
      }
      auto entity = [&](int dim, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
          std::int64_t tag = tk.integer("entity tag");
          for (int k = 0; k < 6; ++k) tk.real("bounding box");
          std::size_t nph = tk.count("number of physical tags");
          for (std::size_t k = 0; k < nph; ++k) {
            std::int64_t p = tk.integer("physical tag");
            if (dim == 1) curve_phys[tag].push_back(p);
          }
          std::size_t nb = tk.count("number of bounding entities");
          for (std::size_t k = 0; k < nb; ++k) tk.integer("bounding entity tag");
        }
      };
      entity(1, nc);
      entity(2, ns);
      entity(3, nv);
      tk.expect_end("$EndEntities");
    } else if (l == "$Nodes") {
      std::size_t nblocks = tk.count("number of node blocks");
      std::size_t n = tk.count("number of nodes");
      tk.integer("min node tag");
      tk.integer("max node tag");
      out.mesh.nodes.reserve(n);
      node_index.reserve(n);
      for (std::size_t b = 0; b < nblocks; ++b) {
        std::int64_t dim = tk.integer("entity dimension");
        tk.integer("entity tag");
        std::int64_t parametric = tk.integer("parametric flag");
        std::size_t k = tk.count("number of nodes in block");
        std::vector<std::int64_t> tags(k);
        for (auto& t : tags) t = tk.integer("node tag");
        for (std::size_t i = 0; i < k; ++i) {
          double x = tk.real("x"), y = tk.real("y");
          tk.real("z");
          if (parametric)
            for (std::int64_t u = 0; u < std::min<std::int64_t>(dim, 2); ++u) tk.real("u");
          if (!node_index.emplace(tags[i], std::uint32_t(out.mesh.nodes.size())).second)
            tk.fail("node tag " + std::to_string(tags[i]) + " appears twice");
          out.mesh.nodes.push_back({x, y});
        }
      }
      if (out.mesh.nodes.size() != n)
        tk.fail("node count mismatch: header " + std::to_string(n) + ", read " +
                std::to_string(out.mesh.nodes.size()));
      tk.expect_end("$EndNodes");
      have_nodes = true;
    } else if (l == "$Elements") {
      if (!have_nodes) tk.fail_at(tk.line() - 1, "$Elements before $Nodes");
      std::size_t nblocks = tk.count("number of element blocks");
      tk.count("number of elements");
      tk.integer("min element tag");
      tk.integer("max element tag");
      auto node = [&](std::size_t line) {
        std::int64_t t = tk.integer("node tag");
        auto it = node_index.find(t);
        if (it == node_index.end())
          tk.fail_at(line, "element refers to missing node " + std::to_string(t));
        return std::int64_t(it->second);
      };
      for (std::size_t b = 0; b < nblocks; ++b) {
        std::int64_t dim = tk.integer("entity dimension");
        std::int64_t etag = tk.integer("entity tag");
        std::int64_t type = tk.integer("element type");
        std::size_t k = tk.count("number of elements in block");
        const int nn = element_nodes(int(type));
        if (nn < 0) tk.fail("element type " + std::to_string(type) + " is not handled");
        for (std::size_t i = 0; i < k; ++i) {
          tk.integer("element tag");
          const std::size_t at = tk.line();
          if (type == 3) {
            std::array<std::uint32_t, 4> q;
            for (auto& v : q) v = std::uint32_t(node(at));
            out.mesh.quads.push_back(q);
            quad_lines.push_back(at);
          } else if (type == 1) {
            std::int64_t a = node(at), c = node(at);
            if (dim == 1) lines.push_back({etag, a, c, at});
          } else {
            for (int j = 0; j < nn; ++j) node(at);
            if (type == 2)
              ++out.triangles;
            else if (dim >= 2)
              ++out.other_elements;
          }
        }
      }
      tk.expect_end("$EndElements");
      have_elements = true;
    } else if (l.starts_with("$")) {
      tk.skip_to("$End" + l.substr(1));
    } else {
      tk.fail_at(tk.line() - 1, "unexpected '" + l + "' outside a section");
    }
  }
  if (!have_format) tk.fail("not an MSH file: no $MeshFormat");
  if (!have_nodes) tk.fail("no $Nodes section");
  if (!have_elements) tk.fail("no $Elements section");

  // Global orientation: counter-clockwise.
  double area2 = 0.0;
  for (const auto& q : out.mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const auto& c = out.mesh.nodes[q[i]];
      const auto& n = out.mesh.nodes[q[(i + 1) % 4]];
      area2 += c.x * n.y - n.x * c.y;
    }
  if (area2 < 0.0)
    for (auto& q : out.mesh.quads) std::reverse(q.begin(), q.end());

  // Directed quad edges, to orient boundary lines with the domain on their left.
  std::unordered_map<std::uint64_t, char> directed;
  const std::uint64_t n = out.mesh.nodes.size();
  directed.reserve(4 * out.mesh.quads.size());
  for (const auto& q : out.mesh.quads)
    for (int i = 0; i < 4; ++i) directed[std::uint64_t(q[i]) * n + q[(i + 1) % 4]] = 1;

  for (const Line& ln : lines) {
    BoundarySegment s;
    s.a = std::uint32_t(ln.a);
    s.b = std::uint32_t(ln.b);
    bool named = false;
    auto it = curve_phys.find(ln.curve);
    if (it != curve_phys.end())
      for (std::int64_t p : it->second) {
        auto nm = curve_phys_names.find(p);
        if (nm != curve_phys_names.end() && parse_edge_name(nm->second, s.ring, s.edge)) {
          named = true;
          break;
        }
      }
    if (!named) {
      s.ring = 0;
      s.edge = std::uint32_t(ln.curve - 1);
    }
    if (!directed.count(std::uint64_t(s.a) * n + s.b) &&
        directed.count(std::uint64_t(s.b) * n + s.a))
      std::swap(s.a, s.b);
    out.mesh.boundary.push_back(s);
  }
  return out;
}

MshContents read_msh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError("cannot open " + path.string());
  char head[4096];
  in.read(head, sizeof head);
  if (std::find(head, head + in.gcount(), '\0') != head + in.gcount())
    throw geometry::InputError(path.string() + ": binary MSH is not supported; write ASCII");
  in.clear();
  in.seekg(0);
  return read_msh(in, path.string());
}

}  // namespace quadra::mesh
