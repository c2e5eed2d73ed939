// quadra quality MESH.msh [--json]: the quality of a mesh file, as text or JSON.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "mesh/io/msh_reader.hpp"
#include "mesh/quality.hpp"

namespace quadra::apps {
namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json histogram_json(const mesh::Histogram& h) {
  json edges = json::array();
  for (double e : h.edges) edges.push_back(number(e));
  return {{"edges", edges}, {"counts", h.counts}, {"below", h.below}, {"above", h.above}};
}

json summary_json(const mesh::MetricSummary& s) {
  return {{"count", s.count},       {"min", number(s.min)},
          {"mean", number(s.mean)}, {"p01", number(s.p01)},
          {"max", number(s.max)},   {"histogram", histogram_json(s.histogram)}};
}

struct Named {
  const char* name;
  const mesh::MetricSummary* summary;
};

std::string fmt(double v, const char* f = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// One histogram as "  [lo, hi)  count  ####".
void print_histogram(std::ostream& out, const mesh::Histogram& h, std::size_t total) {
  if (h.below) out << "    below " << fmt(h.edges.front()) << ": " << h.below << "\n";
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const double share = total ? double(h.counts[i]) / double(total) : 0.0;
    char line[128];
    std::snprintf(line, sizeof line, "    [%9.4g, %9.4g%c %8llu  %5.1f%%  ", h.edges[i],
                  h.edges[i + 1], i + 1 == h.counts.size() ? ']' : ')',
                  static_cast<unsigned long long>(h.counts[i]), 100.0 * share);
    out << line << std::string(std::size_t(std::lround(40.0 * share)), '#') << "\n";
  }
  if (h.above) out << "    above " << fmt(h.edges.back()) << ": " << h.above << "\n";
}

int run(const std::string& path, bool as_json) {
  const mesh::MshContents contents = mesh::read_msh(path);
  const mesh::QualityReport r = mesh::mesh_quality(contents.mesh);
  const Named metrics[] = {{"scaled_jacobian", &r.scaled_jacobian},
                           {"min_angle", &r.min_angle},
                           {"max_angle", &r.max_angle},
                           {"edge_ratio", &r.edge_ratio},
                           {"eta", &r.eta},
                           {"area", &r.area}};
  const bool all_quad = contents.triangles == 0 && contents.other_elements == 0;
  if (as_json) {
    json j;
    j["mesh"] = path;
    j["msh_version"] = contents.version;
    j["nodes"] = r.nodes;
    j["quads"] = r.quads;
    j["triangles"] = contents.triangles;
    j["other_2d"] = contents.other_elements;
    j["all_quad"] = all_quad;
    j["inverted"] = r.inverted;
    j["invalid"] = r.invalid;
    j["boundary_segments"] = contents.mesh.boundary.size();
    // Flat figures under meshcheck's names, for scripts that compare the two.
    j["sj_min"] = number(r.scaled_jacobian.min);
    j["sj_mean"] = number(r.scaled_jacobian.mean);
    j["sj_p01"] = number(r.scaled_jacobian.p01);
    j["sj_below_0_3"] = r.sj_below_0_3;
    j["angle_min"] = number(r.min_angle.min);
    j["angle_max"] = number(r.max_angle.max);
    j["angles_in_45_135"] = number(r.angles_in_45_135);
    j["eta_min"] = number(r.eta.min);
    j["eta_mean"] = number(r.eta.mean);
    j["edge_ratio_mean"] = number(r.edge_ratio.mean);
    j["edge_ratio_max"] = number(r.edge_ratio.max);
    j["interior_nodes"] = r.interior_nodes;
    j["irregular_nodes"] = r.irregular_nodes;
    j["irregular_fraction"] = r.irregular_fraction;
    json val = json::object();
    for (const auto& [k, c] : r.valence_histogram) val[std::to_string(k)] = c;
    j["valence_histogram"] = val;
    json m = json::object();
    for (const Named& n : metrics) m[n.name] = summary_json(*n.summary);
    j["metrics"] = m;
    std::cout << j.dump(1) << "\n";
    return 0;
  }

  std::ostream& out = std::cout;
  out << path << " (MSH " << contents.version << "): " << r.nodes << " nodes, " << r.quads
      << " quads, " << contents.triangles << " triangles, " << contents.other_elements
      << " other 2D elements, " << contents.mesh.boundary.size() << " boundary segments\n";
  if (!all_quad) out << "not all-quad: only the quads are measured below\n";
  out << "invalid quads (a corner >= 180 deg, degenerate or inverted): " << r.invalid
      << ", inverted: " << r.inverted << "\n";
  out << "irregular interior nodes (valence != 4): " << r.irregular_nodes << " of "
      << r.interior_nodes << " (" << fmt(100.0 * r.irregular_fraction, "%.2f") << "%)\n";
  if (r.quads == 0) {
    out << "no quads to measure\n";
    return 0;
  }
  char head[160];
  std::snprintf(head, sizeof head, "%-16s %14s %14s %14s %14s\n", "metric", "min", "mean", "p01",
                "max");
  out << "\n" << head;
  for (const Named& n : metrics) {
    char line[160];
    std::snprintf(line, sizeof line, "%-16s %14.6g %14.6g %14.6g %14.6g\n", n.name, n.summary->min,
                  n.summary->mean, n.summary->p01, n.summary->max);
    out << line;
  }
  for (const Named& n : metrics) {
    out << "\n"
        << n.name << (std::string(n.name) == "area" ? " (bins relative to the mean)" : "") << ":\n";
    print_histogram(out, n.summary->histogram, n.summary->count);
  }
  return 0;
}

}  // namespace

void add_quality_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "quality", "Quality of a mesh (MSH 4.1): scaled Jacobian, angles, edge ratio, eta, area");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  cmd->add_option("mesh", *path, "mesh file (Gmsh MSH 4.1 ASCII)")->required();
  cmd->add_flag("--json", *as_json, "print the report as JSON on stdout");
  cmd->callback(
      [&action, path, as_json] { action = [path, as_json] { return run(*path, *as_json); }; });
}

}  // namespace quadra::apps
