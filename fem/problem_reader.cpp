// The heat problem reader: strict JSON checking with a JSON path in every message.
#include "fem/problem_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"

namespace quadra::fem {
namespace {

using nlohmann::json;

/// Checks one problem document; every failure names source and JSON path.
class ProblemParser {
 public:
  ProblemParser(const std::filesystem::path& base_dir, std::string source)
      : base_dir_(base_dir), source_(std::move(source)) {}

  HeatProblem parse(const json& doc) {
    HeatProblem problem;
    problem.source = source_;
    expect_object(doc, "");
    allow_keys(doc, "",
               {"description", "polygon", "holes", "element_size", "mesh", "weights", "material",
                "boundary", "solver", "isotherms"});
    read_domain(doc, problem);
    problem.element_size = positive_number(required(doc, "element_size", ""), "element_size");
    read_mesh(doc, problem);
    if (doc.contains("material")) problem.material = read_material(doc["material"]);
    read_boundary(doc, problem);
    if (doc.contains("solver")) problem.solver = read_solver(doc["solver"]);
    if (doc.contains("isotherms")) problem.isotherms = read_isotherms(doc["isotherms"]);
    return problem;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw geometry::InputError(source_ + ": " + (path.empty() ? "" : path + ": ") + what);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  void expect_object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, std::string("expected an object, found ") + v.type_name());
  }

  void allow_keys(const json& obj, const std::string& path,
                  std::initializer_list<const char*> keys) const {
    for (const auto& item : obj.items()) {
      // A named reference, not a structured binding: clang < 16 cannot capture bindings.
      const std::string& key = item.key();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string list;
        for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
        fail(join(path, key), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const json& required(const json& obj, const char* key, const std::string& path) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing \"") + key + "\"");
    return *it;
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, std::string("expected a number, found ") + v.type_name());
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "not a finite number");
    return x;
  }

  double positive_number(const json& v, const std::string& path) const {
    const double x = number(v, path);
    if (!(x > 0.0)) fail(path, "must be > 0, found " + v.dump());
    return x;
  }

  /// A number or an expression in x and y.
  Field field(const json& v, const std::string& path) const {
    if (v.is_number()) return Field(number(v, path));
    if (v.is_string()) {
      try {
        return Field::expression(v.get<std::string>(), path);
      } catch (const geometry::InputError& e) {
        throw geometry::InputError(source_ + ": " + e.what());
      }
    }
    fail(path, std::string("expected a number or an expression string, found ") + v.type_name());
  }

  /// A field that must be > 0 (strict) or ≥ 0; constants are checked here, expressions where
  /// they are evaluated (the assembly names the same path).
  Field signed_field(const json& v, const std::string& path, bool strictly_positive) const {
    Field f = field(v, path);
    if (f.is_constant()) {
      if (strictly_positive && !(f.value() > 0.0)) fail(path, "must be > 0, found " + v.dump());
      if (!strictly_positive && !(f.value() >= 0.0)) fail(path, "must be >= 0, found " + v.dump());
    }
    return f;
  }

  geometry::RawRing inline_ring(const json& v, const std::string& path) const {
    if (!v.is_array())
      fail(path, std::string("expected an array of [x, y], found ") + v.type_name());
    geometry::RawRing ring;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = index(path, i);
      if (!v[i].is_array() || v[i].size() != 2) fail(p, "expected [x, y]");
      ring.points.push_back({number(v[i][0], index(p, 0)), number(v[i][1], index(p, 1))});
      ring.lines.push_back(0);
    }
    return ring;
  }

  void read_domain(const json& doc, HeatProblem& problem) const {
    const json& poly = required(doc, "polygon", "");
    geometry::RawPolygon raw;
    if (poly.is_string()) {
      if (doc.contains("holes")) {
        fail("holes", "holes go in the polygon file when \"polygon\" is a path");
      }
      std::filesystem::path file = poly.get<std::string>();
      if (file.is_relative()) file = base_dir_ / file;
      try {
        raw = geometry::read_polygon(file.string());
      } catch (const geometry::InputError& e) {
        fail("polygon", e.what());
      }
    } else {
      raw.source = source_ + ": polygon";
      raw.rings.push_back(inline_ring(poly, "polygon"));
      if (doc.contains("holes")) {
        const json& holes = doc["holes"];
        if (!holes.is_array()) fail("holes", "expected an array of rings");
        for (std::size_t h = 0; h < holes.size(); ++h) {
          raw.rings.push_back(inline_ring(holes[h], index("holes", h)));
        }
      }
    }
    geometry::ValidationReport report;
    try {
      report = geometry::validate(raw);
    } catch (const geometry::InputError& e) {
      if (std::string(e.what()).rfind(source_, 0) == 0) throw;
      fail("polygon", e.what());
    }
    problem.polygon = report.polygon;
    for (const std::size_t n : report.vertices_as_read) {
      problem.edge_condition.emplace_back(n, kInsulated);
    }
  }

  void read_mesh(const json& doc, HeatProblem& problem) const {
    if (doc.contains("mesh")) {
      const json& m = doc["mesh"];
      const std::string name = m.is_string() ? m.get<std::string>() : "";
      if (name == "direct") {
        problem.mesh = MeshMethod::Direct;
      } else if (name == "orthogonal") {
        problem.mesh = MeshMethod::Orthogonal;
      } else {
        fail("mesh", "expected \"direct\" or \"orthogonal\", found " + m.dump());
      }
    }
    if (doc.contains("weights")) {
      const json& w = doc["weights"];
      if (!w.is_array() || w.size() != 4) fail("weights", "expected [c1, c2, c3, c4]");
      double c[4];
      for (int i = 0; i < 4; ++i) {
        c[i] = number(w[i], index("weights", i));
        if (c[i] < 0.0) fail(index("weights", i), "must be >= 0");
      }
      problem.weights = {c[0], c[1], c[2], c[3]};
    }
  }

  Material read_material(const json& m) const {
    expect_object(m, "material");
    allow_keys(m, "material", {"k", "Q"});
    Material material;
    if (m.contains("k")) {
      const json& k = m["k"];
      if (k.is_object()) {
        allow_keys(k, "material.k", {"k0", "k1"});
        material.k0 = signed_field(required(k, "k0", "material.k"), "material.k.k0", true);
        if (k.contains("k1")) material.k1 = field(k["k1"], "material.k.k1");
      } else {
        material.k0 = signed_field(k, "material.k", true);
      }
    }
    if (m.contains("Q")) material.source = field(m["Q"], "material.Q");
    return material;
  }

  ConditionType condition_type(const json& c, const std::string& path) const {
    const json& t = required(c, "type", path);
    const std::string name = t.is_string() ? t.get<std::string>() : "";
    if (name == "dirichlet") return ConditionType::Dirichlet;
    if (name == "neumann" || name == "insulated") return ConditionType::Neumann;
    if (name == "convective") return ConditionType::Convective;
    fail(join(path, "type"),
         "unknown type " + t.dump() + " (expected dirichlet, neumann, convective or insulated)");
  }

  BoundaryCondition read_condition(const json& c, const std::string& path) const {
    BoundaryCondition bc;
    bc.where = path;
    bc.type = condition_type(c, path);
    const std::string type = c["type"].get<std::string>();
    if (type == "dirichlet") {
      allow_keys(c, path, {"edges", "hole", "type", "T"});
      bc.value = field(required(c, "T", path), join(path, "T"));
    } else if (type == "neumann") {
      allow_keys(c, path, {"edges", "hole", "type", "q"});
      bc.value = field(required(c, "q", path), join(path, "q"));
    } else if (type == "insulated") {
      allow_keys(c, path, {"edges", "hole", "type"});
    } else {
      allow_keys(c, path, {"edges", "hole", "type", "h", "T_inf"});
      bc.h = signed_field(required(c, "h", path), join(path, "h"), false);
      bc.t_inf = field(required(c, "T_inf", path), join(path, "T_inf"));
    }
    return bc;
  }

  std::uint32_t ring_of(const json& c, const std::string& path, const HeatProblem& p) const {
    if (!c.contains("hole")) return 0;
    const json& h = c["hole"];
    const std::string hp = join(path, "hole");
    if (!h.is_number_integer() || h.get<long long>() < 0) {
      fail(hp, "expected a hole index >= 0, found " + h.dump());
    }
    const auto hole = h.get<long long>();
    const auto holes = static_cast<long long>(p.edge_condition.size()) - 1;
    if (hole >= holes) {
      fail(hp, "hole " + std::to_string(hole) + " does not exist (the polygon has " +
                   std::to_string(holes) + (holes == 1 ? " hole)" : " holes)"));
    }
    return static_cast<std::uint32_t>(hole + 1);
  }

  std::vector<std::uint32_t> edges_of(const json& c, const std::string& path, std::size_t count,
                                      const std::string& ring_name) const {
    const json& e = required(c, "edges", path);
    const std::string ep = join(path, "edges");
    std::vector<std::uint32_t> edges;
    if (e.is_string() && e.get<std::string>() == "all") {
      for (std::size_t i = 0; i < count; ++i) edges.push_back(static_cast<std::uint32_t>(i));
      return edges;
    }
    if (!e.is_array()) fail(ep, "expected an array of edge indices or \"all\"");
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (!e[i].is_number_integer() || e[i].get<long long>() < 0) {
        fail(index(ep, i), "expected an edge index >= 0, found " + e[i].dump());
      }
      const auto edge = e[i].get<long long>();
      if (static_cast<std::size_t>(edge) >= count) {
        fail(index(ep, i), "edge " + std::to_string(edge) + " does not exist (" + ring_name +
                               " has edges 0.." + std::to_string(count - 1) + ")");
      }
      edges.push_back(static_cast<std::uint32_t>(edge));
    }
    return edges;
  }

  void read_boundary(const json& doc, HeatProblem& problem) const {
    const json& list = required(doc, "boundary", "");
    if (!list.is_array()) fail("boundary", "expected an array of conditions");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = index("boundary", i);
      const json& c = list[i];
      expect_object(c, path);
      BoundaryCondition bc = read_condition(c, path);
      const std::uint32_t ring = ring_of(c, path, problem);
      const std::string ring_name =
          ring == 0 ? "the outer ring" : "hole " + std::to_string(ring - 1);
      auto& slots = problem.edge_condition[ring];
      const auto edges = edges_of(c, path, slots.size(), ring_name);
      const auto id = static_cast<std::uint32_t>(problem.conditions.size());
      for (std::size_t k = 0; k < edges.size(); ++k) {
        if (slots[edges[k]] == id) {  // listed twice in this condition, not yet in conditions
          const auto first = std::find(edges.begin(), edges.begin() + k, edges[k]) - edges.begin();
          fail(index(join(path, "edges"), k),
               "edge " + std::to_string(edges[k]) + " of " + ring_name + " is listed twice (also " +
                   index(join(path, "edges"), static_cast<std::size_t>(first)) + ")");
        }
        if (slots[edges[k]] != kInsulated) {
          fail(index(join(path, "edges"), k), "edge " + std::to_string(edges[k]) + " of " +
                                                  ring_name + " already has a condition (" +
                                                  problem.conditions[slots[edges[k]]].where + ")");
        }
        slots[edges[k]] = id;
      }
      problem.conditions.push_back(std::move(bc));
    }
    require_not_singular(problem);
  }

  /// Without a Dirichlet or convective edge (h > 0) T is defined only up to a constant.
  void require_not_singular(const HeatProblem& problem) const {
    for (const auto& ring : problem.edge_condition) {
      for (const std::uint32_t id : ring) {
        if (id == kInsulated) continue;
        const BoundaryCondition& bc = problem.conditions[id];
        if (bc.type == ConditionType::Dirichlet) return;
        if (bc.type == ConditionType::Convective && !(bc.h.is_constant() && bc.h.value() == 0.0))
          return;
      }
    }
    fail("boundary",
         "no edge has a Dirichlet or convective condition: the temperature is not determined "
         "(the problem is singular)");
  }

  SolverSettings read_solver(const json& s) const {
    expect_object(s, "solver");
    allow_keys(
        s, "solver",
        {"method", "picard_tolerance", "max_iterations", "cg_tolerance", "cg_max_iterations"});
    SolverSettings settings;
    if (s.contains("method")) {
      const json& m = s["method"];
      if (!m.is_string()) fail("solver.method", "expected a string");
      try {
        settings.linear.method = parse_solver_method(m.get<std::string>());
      } catch (const std::invalid_argument& e) {
        fail("solver.method", e.what());
      }
    }
    if (s.contains("picard_tolerance")) {
      settings.picard_tolerance = positive_number(s["picard_tolerance"], "solver.picard_tolerance");
    }
    if (s.contains("max_iterations")) {
      settings.max_iterations = positive_integer(s["max_iterations"], "solver.max_iterations");
    }
    if (s.contains("cg_tolerance")) {
      settings.linear.cg_tolerance = positive_number(s["cg_tolerance"], "solver.cg_tolerance");
    }
    if (s.contains("cg_max_iterations")) {
      settings.linear.cg_max_iterations =
          positive_integer(s["cg_max_iterations"], "solver.cg_max_iterations");
    }
    return settings;
  }

  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, std::string("expected true or false, found ") + v.dump());
    return v.get<bool>();
  }

  IsothermSettings read_isotherms(const json& s) const {
    expect_object(s, "isotherms");
    allow_keys(s, "isotherms", {"levels", "count", "smooth", "saddle", "show_mesh"});
    IsothermSettings settings;
    if (s.contains("levels") == s.contains("count"))
      fail("isotherms", "expected exactly one of \"levels\" (a list) and \"count\"");
    if (s.contains("levels")) {
      const json& l = s["levels"];
      if (!l.is_array() || l.empty())
        fail("isotherms.levels", "expected a non-empty array of temperatures");
      for (std::size_t i = 0; i < l.size(); ++i) {
        const double v = number(l[i], index("isotherms.levels", i));
        for (std::size_t j = 0; j < i; ++j)
          if (settings.levels[j] == v)
            fail(index("isotherms.levels", i),
                 l[i].dump() + " is already isotherms.levels[" + std::to_string(j) + "]");
        settings.levels.push_back(v);
      }
    } else {
      const json& c = s["count"];
      if (!c.is_number_integer() || c.get<long long>() < 1 || c.get<long long>() > 1000)
        fail("isotherms.count", "expected an integer from 1 to 1000, found " + c.dump());
      settings.count = static_cast<int>(c.get<long long>());
    }
    if (s.contains("smooth")) settings.smooth = boolean(s["smooth"], "isotherms.smooth");
    if (s.contains("show_mesh"))
      settings.show_mesh = boolean(s["show_mesh"], "isotherms.show_mesh");
    if (s.contains("saddle")) {
      const json& r = s["saddle"];
      try {
        if (!r.is_string()) throw std::invalid_argument("expected decider, mean or neighbour");
        settings.saddle = parse_saddle_rule(r.get<std::string>());
      } catch (const std::invalid_argument& e) {
        fail("isotherms.saddle", std::string(e.what()) + ", found " + r.dump());
      }
    }
    return settings;
  }

  int positive_integer(const json& v, const std::string& path) const {
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 1000000000) {
      fail(path, "expected an integer >= 1, found " + v.dump());
    }
    return static_cast<int>(v.get<long long>());
  }

  std::filesystem::path base_dir_;
  std::string source_;
};

/// "FILE:LINE:COLUMN" of a byte offset (1-based) in text.
std::string position_of(const std::string& file, const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

HeatProblem parse_problem(const json& doc, const std::filesystem::path& base_dir,
                          const std::string& source) {
  return ProblemParser(base_dir, source).parse(doc);
}

HeatProblem read_problem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError(path.string() + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line L, …".
    if (const auto colon = what.find("] "); colon != std::string::npos)
      what = what.substr(colon + 2);
    // … and repeats the position we already give as FILE:LINE:COLUMN.
    if (what.rfind("parse error at line ", 0) == 0) {
      if (const auto colon = what.find(": "); colon != std::string::npos)
        what = what.substr(colon + 2);
    }
    throw geometry::InputError(position_of(path.string(), text, e.byte) +
                               ": invalid JSON: " + what);
  } catch (const json::exception& e) {
    // e.g. out_of_range 406: a number beyond double's range (1e400) is input, not a bug.
    throw geometry::InputError(path.string() + ": invalid JSON: " + e.what());
  }
  return parse_problem(doc, path.parent_path(), path.string());
}

}  // namespace quadra::fem
