// quadra mesh POLYGON -a SIZE -o OUT: the direct all-quad mesher from the command line.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "apps/commands.hpp"
#include "geometry/input_error.hpp"
#include "geometry/number_parse.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/cgal_triangle_mesher.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/io/dcel_picture.hpp"
#include "mesh/io/mixed_msh_writer.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/io/svg_writer.hpp"
#include "mesh/io/vtu_writer.hpp"
#include "mesh/mixed_quality.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"
#include "mesh/tri_merge.hpp"

namespace quadra::apps {

namespace {

/// What the user asked for on the command line.
struct MeshArgs {
  std::string polygon;
  double size = 0.0;
  std::string output;
  std::string weights;
  bool no_rotate = false;
  bool no_layers = false;  ///< --no-layers: no graded layers along dense rings
  bool no_smooth = false;
  int smooth_iterations = mesh::MeshOptions{}.smoothing_iterations;
  int threads = 0;  ///< --threads N: threads of split and fill planning, smoothing (0: all cores)
  std::string stats;
  bool color_quality = false;
  std::uint64_t max_elements = mesh::MeshOptions{}.max_elements;
  double time_limit = 0.0;          ///< --time-limit S (0: none)
  std::uint64_t max_memory_mb = 0;  ///< --max-memory MB (0: the available memory)
  std::string method = "direct";    ///< direct | tri-merge | cgal-triangles
  bool matching = false;            ///< tri-merge: maximum-weight matching instead of greedy
  /// tri-merge: a merged quad's scaled Jacobian must exceed this (--merge-min-sj)
  double merge_min_sj = mesh::kDefaultMergeMinScaledJacobian;
  std::string stages;                 ///< --stages DIR: a picture of the DCEL after each stage
  std::string stages_format = "png";  ///< --stages-format png | svg
};

/// Parses "c1,c2,c3,c4" into cost weights; each a finite number >= 0.
mesh::CostWeights parse_weights(const std::string& text) {
  mesh::CostWeights w;
  if (text.empty()) return w;
  std::vector<double> v;
  std::stringstream in(text);
  std::string tok;
  while (std::getline(in, tok, ',')) {
    double x = std::nan("");  // stays NaN if tok is not a number
    try {
      x = geometry::parse_number(tok, "");
    } catch (const geometry::InputError&) {
    }
    if (!std::isfinite(x) || x < 0.0)
      throw geometry::InputError("--weights: '" + tok + "' is not a finite number >= 0");
    v.push_back(x);
  }
  if (v.size() != 4)
    throw geometry::InputError("--weights: expected 4 comma-separated numbers c1,c2,c3,c4, got " +
                               std::to_string(v.size()));
  return {v[0], v[1], v[2], v[3]};
}

/// Writes the mesh in the format that the extension of path names.
void write_output(const std::filesystem::path& path, const mesh::QuadMesh& quads,
                  bool color_quality) {
  const std::string ext = path.extension().string();
  if (ext == ".msh") return mesh::write_msh(path, quads);
  if (ext == ".vtu") return mesh::write_vtu(path, quads);
  if (ext == ".svg" || ext == ".png" || ext == ".pdf") {
    mesh::PictureOptions picture;
    picture.color_by_quality = color_quality;
    return mesh::write_mesh_picture(path, quads, picture);
  }
  throw geometry::InputError("-o " + path.string() +
                             ": unknown extension (use .msh, .vtu, .svg, .png or .pdf)");
}

/// --stages DIR: makes DIR (an InputError naming it if that fails) and returns an observer that
/// writes DIR/<k>-<stage>.<format> after stage k, each atomically, about 800 px wide, and adds
/// "<file>: F faces, N nodes" to lines.
mesh::StageObserver stage_pictures(const MeshArgs& args, std::vector<std::string>& lines) {
  if (args.stages.empty()) return {};
  const std::filesystem::path dir(args.stages);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && !std::filesystem::is_directory(dir, ec))
    ec = std::make_error_code(std::errc::not_a_directory);
  if (ec)
    throw geometry::InputError("--stages " + args.stages +
                               ": cannot create the directory: " + ec.message());
  return [dir, format = args.stages_format, &lines, k = 0](const char* stage,
                                                           const mesh::Dcel& dcel) mutable {
    const std::string name = std::to_string(++k) + "-" + stage;
    const std::filesystem::path file = dir / (name + "." + format);
    mesh::PictureOptions picture;
    picture.size_px = 760.0;
    picture.edge_width_px = 0.9;
    mesh::write_dcel_picture(file, dcel, std::to_string(k) + ". " + stage, picture);
    const mesh::DcelPictureCounts c = mesh::dcel_picture_counts(dcel);
    const auto count = [](std::uint32_t n, const char* what) {
      return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    lines.push_back(file.string() + ": " + count(c.faces, "face") + ", " + count(c.nodes, "node"));
  };
}

/// The figures of STATS.json.
nlohmann::json stats_json(const mesh::MeshResult& result) {
  const mesh::QualityReport q = mesh::mesh_quality(result.mesh);
  nlohmann::json seconds = {{"total", result.times.total()}};
  for (const auto& [name, t] : result.times.stages) seconds[name] = t;
  return {{"quads", result.mesh.quads.size()},
          {"nodes", result.mesh.nodes.size()},
          {"triangles", 0},
          {"invalid", q.invalid},
          {"sj_min", q.scaled_jacobian.min},
          {"sj_p01", q.scaled_jacobian.p01},
          {"sj_mean", q.scaled_jacobian.mean},
          {"eta_min", q.eta.min},
          {"eta_mean", q.eta.mean},
          {"angle_min", q.min_angle.min},
          {"angle_max", q.max_angle.max},
          {"edge_ratio_max", q.edge_ratio.max},
          {"irregular_fraction", q.irregular_fraction},
          {"seconds", seconds}};
}

/// The figures of STATS.json for a baseline (mixed) mesh: the keys of stats_json.
nlohmann::json mixed_stats_json(const mesh::MixedMesh& m, std::size_t cgal_triangles,
                                double seconds) {
  const mesh::MixedQualityReport q = mesh::mixed_mesh_quality(m);
  return {{"quads", m.quads.size()},
          {"nodes", m.nodes.size()},
          {"triangles", m.triangles.size()},
          {"cgal_triangles", cgal_triangles},
          {"triangle_min_angle", q.triangle_min_angle},
          {"invalid", q.invalid},
          {"sj_min", q.quads.scaled_jacobian.min},
          {"sj_p01", q.quads.scaled_jacobian.p01},
          {"sj_mean", q.quads.scaled_jacobian.mean},
          {"eta_min", q.quads.eta.min},
          {"eta_mean", q.quads.eta.mean},
          {"angle_min", q.quads.min_angle.min},
          {"angle_max", q.quads.max_angle.max},
          {"edge_ratio_max", q.quads.edge_ratio.max},
          {"irregular_fraction", q.irregular_fraction},
          {"seconds", {{"total", seconds}}}};
}

/// --method tri-merge / cgal-triangles: CGAL's triangles, merged into quads or not; .msh only.
int run_baseline(const MeshArgs& args, const geometry::Polygon& polygon) {
  if (std::filesystem::path(args.output).extension() != ".msh")
    throw geometry::InputError("-o " + args.output + ": --method " + args.method +
                               " writes .msh only (quads and triangles)");
  mesh::TriangleMeshOptions options;
  options.size = args.size;
  options.max_elements = args.max_elements;
  const auto start = std::chrono::steady_clock::now();
  mesh::MixedMesh m = mesh::triangulate_polygon(polygon, options);
  const std::size_t cgal_triangles = m.triangles.size();
  if (args.method == "tri-merge")
    m = mesh::merge_triangles(
        m, args.matching ? mesh::MergeMethod::matching : mesh::MergeMethod::greedy,
        args.merge_min_sj);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  mesh::write_msh(std::filesystem::path(args.output), m);
  if (!args.stats.empty())
    mesh::io::write_file_atomically(args.stats, [&](std::ostream& out) {
      nlohmann::json j = mixed_stats_json(m, cgal_triangles, seconds);
      if (args.method == "tri-merge") j["merge_min_sj"] = args.merge_min_sj;
      out << j.dump(2) << "\n";
    });
  std::cout << args.output << ": " << m.quads.size() << " quads, " << m.triangles.size()
            << " triangles left";
  if (args.method == "tri-merge") std::cout << " (of " << cgal_triangles << " CGAL triangles)";
  std::cout << ", " << m.nodes.size() << " nodes, " << seconds << " s\n";
  return 0;
}

int run_mesh(const MeshArgs& args) {
  const geometry::ValidationReport report =
      geometry::validate(geometry::read_polygon(args.polygon));
  if (args.method != "direct") return run_baseline(args, report.polygon);
  mesh::MeshOptions options;
  options.size = args.size;
  options.weights = parse_weights(args.weights);
  options.rotate = !args.no_rotate;
  options.layers = !args.no_layers;
  options.smooth = !args.no_smooth;
  if (args.smooth_iterations < 0)
    throw geometry::InputError("--smooth-iterations: must be >= 0, got " +
                               std::to_string(args.smooth_iterations));
  options.smoothing_iterations = args.smooth_iterations;
  options.threads = args.threads;
  options.max_elements = args.max_elements;
  options.time_limit = args.time_limit;
  options.max_memory = args.max_memory_mb << 20;
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto progress = [tty](const std::string& stage) {
    if (tty) std::cerr << "\rquadra mesh: " << stage << "...        " << std::flush;
  };
  std::vector<std::string> stage_lines;
  const mesh::MeshResult result =
      mesh::mesh_polygon(report.polygon, options, progress, stage_pictures(args, stage_lines));
  if (tty) std::cerr << "\r" << std::string(40, ' ') << "\r";
  write_output(args.output, result.mesh, args.color_quality);
  if (!args.stats.empty())
    mesh::io::write_file_atomically(
        args.stats, [&](std::ostream& out) { out << stats_json(result).dump(2) << "\n"; });
  std::cout << args.output << ": " << result.mesh.quads.size() << " quads, "
            << result.mesh.nodes.size() << " nodes, " << result.times.total() << " s\n";
  for (const auto& line : stage_lines) std::cout << line << "\n";
  return 0;
}

}  // namespace

void add_mesh_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<MeshArgs>();
  auto* cmd = app.add_subcommand("mesh", "Mesh a polygon into quadrilaterals only");
  cmd->add_option("polygon", args->polygon, "Polygon file (.poly.txt, .poly, .geojson)")
      ->required();
  cmd->add_option("-a,--size", args->size, "Element size a (polygon units)")->required();
  cmd->add_option("-o,--output", args->output, "Output: .msh, .vtu, .svg, .png or .pdf")
      ->required();
  cmd->add_option("--weights", args->weights, "Splitting cost weights c1,c2,c3,c4");
  cmd->add_flag("--no-layers", args->no_layers,
                "Skip the graded layers of quads along rings subdivided much finer than a");
  cmd->add_flag("--no-rotate", args->no_rotate,
                "Skip the edge rotations that even node valences before smoothing");
  cmd->add_flag("--no-smooth", args->no_smooth, "Skip smoothing");
  cmd->add_option("--smooth-iterations", args->smooth_iterations,
                  "Most smoothing sweeps (default 60; stops earlier when settled)");
  cmd->add_option("--threads", args->threads,
                  "Threads of the split and fill face plans and of smoothing (default 0: all "
                  "cores); the mesh is the same for any N")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--color-quality", args->color_quality,
                "Pictures: colour quads by scaled Jacobian, with a legend");
  cmd->add_option("--stats", args->stats, "Write quality figures and timings as JSON");
  cmd->add_option("--max-elements", args->max_elements, "Refuse sizes giving more quads than this");
  cmd->add_option("--time-limit", args->time_limit,
                  "Give up meshing after S seconds with a message (default 0: no limit)");
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "Refuse sizes whose memory estimate exceeds MB (default: the available memory)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  cmd->add_option("--method", args->method,
                  "direct (default: all quads), tri-merge (CGAL triangles merged into quads, "
                  "leftover triangles kept) or cgal-triangles (CGAL's triangle mesh)")
      ->check(CLI::IsMember({"direct", "tri-merge", "cgal-triangles"}));
  cmd->add_flag("--matching", args->matching,
                "tri-merge: merge by maximum-weight matching (Boost.Graph) instead of greedily");
  cmd->add_option("--merge-min-sj", args->merge_min_sj,
                  "tri-merge: merge two triangles only into a strictly convex quad whose scaled "
                  "Jacobian exceeds this, in [0, 1] (default 0.2)")
      ->check(CLI::Range(0.0, 1.0));
  auto* stages = cmd->add_option("--stages", args->stages,
                                 "Write a picture of the mesh after each stage into DIR "
                                 "(1-subdivide_boundary.png ... 7-smooth.png)");
  cmd->add_option("--stages-format", args->stages_format, "--stages pictures: png (default) or svg")
      ->check(CLI::IsMember({"png", "svg"}))
      ->needs(stages);
  cmd->callback([args, cmd, &action] {
    for (const char* tri_merge_only : {"--matching", "--merge-min-sj"})
      if (cmd->count(tri_merge_only) > 0 && args->method != "tri-merge")
        throw CLI::ValidationError(tri_merge_only, "applies to --method tri-merge only");
    if (args->method != "direct")
      for (const char* direct_only : {"--weights", "--no-layers", "--no-rotate", "--no-smooth",
                                      "--smooth-iterations", "--color-quality", "--stages"})
        if (cmd->count(direct_only) > 0)
          throw CLI::ValidationError(direct_only, "applies to --method direct only");
    action = [args] { return run_mesh(*args); };
  });
}

}  // namespace quadra::apps
