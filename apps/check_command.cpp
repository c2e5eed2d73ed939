// quadra check POLYGON [--json]: read and validate a polygon, report what was found and repaired.
//
// Output (text): the file, ring and vertex counts (validated, and as read), each ring's
// orientation as read, the signed area of the validated polygon (outer minus holes, squared
// input units), the reflex-vertex count (exact predicates; outer ring and holes) and every
// repair. With --json the same facts as one JSON object. Exit status 0 when the polygon is
// usable; invalid input throws InputError, which main() prints as "quadra: error: ..." (exit 1).
#include <CLI/CLI.hpp>

#include <charconv>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/commands.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/validate.hpp"

namespace quadra::apps {
namespace {

std::string shortest(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

const char* orientation_name(int o) {
  return o > 0 ? "counter-clockwise" : (o < 0 ? "clockwise" : "undetermined");
}

int run_check(const std::string& path, bool as_json) {
  using namespace quadra::geometry;
  const RawPolygon raw = read_polygon(path);
  const ValidationReport report = validate(raw);
  const Polygon& poly = report.polygon;
  const double area = signed_area(poly);
  const std::size_t reflex = reflex_count(poly);
  std::size_t vertices = poly.outer.points.size(), vertices_as_read = 0;
  for (const Ring& h : poly.holes) vertices += h.points.size();
  for (std::size_t n : report.vertices_as_read) vertices_as_read += n;
  auto ring_size = [&](std::size_t r) {
    return r == 0 ? poly.outer.points.size() : poly.holes[r - 1].points.size();
  };
  const std::size_t rings = 1 + poly.holes.size();

  if (as_json) {
    nlohmann::json out;
    out["polygon"] = path;
    out["valid"] = true;
    out["rings"] = rings;
    out["holes"] = poly.holes.size();
    out["vertices"] = vertices;
    out["vertices_as_read"] = vertices_as_read;
    out["ring_details"] = nlohmann::json::array();
    for (std::size_t r = 0; r < rings; ++r) {
      out["ring_details"].push_back(
          {{"ring", r},
           {"label", ring_label(r)},
           {"vertices", ring_size(r)},
           {"vertices_as_read", report.vertices_as_read[r]},
           {"orientation_as_read", orientation_name(report.orientation_as_read[r])}});
    }
    out["area"] = area;
    out["reflex_vertices"] = reflex;
    out["repairs"] = report.repairs;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "polygon: " << path << "\n"
            << "rings: " << rings << " (outer + " << poly.holes.size() << " hole"
            << (poly.holes.size() == 1 ? "" : "s") << ")\n"
            << "vertices: " << vertices << " (" << vertices_as_read << " as read)\n";
  for (std::size_t r = 0; r < rings; ++r) {
    std::cout << "  " << ring_label(r) << ": " << ring_size(r) << " vertices ("
              << report.vertices_as_read[r] << " as read), "
              << orientation_name(report.orientation_as_read[r]) << " as read\n";
  }
  std::cout << "area: " << shortest(area) << "\n"
            << "reflex vertices: " << reflex << "\n"
            << "repairs: " << report.repairs.size() << "\n";
  for (const std::string& line : report.repairs) std::cout << "  " << line << "\n";
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check",
                                 "Read and validate a polygon; report counts, area, "
                                 "orientation, reflex vertices and repairs");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  cmd->add_option("POLYGON", *path, "polygon file (.poly.txt, .txt, .poly, .geojson, .json)")
      ->required();
  cmd->add_flag("--json", *as_json, "print the report as JSON");
  cmd->callback([&action, path, as_json] {
    action = [path, as_json] { return run_check(*path, *as_json); };
  });
}

}  // namespace quadra::apps
