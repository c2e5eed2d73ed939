// quadra bench: the direct mesher side by side with the tri-merge baseline, CGAL's triangle
// mesher and (when built in) Gmsh, in one process; one row per method, polygon and size.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/gmsh_mesher.hpp"
#include "apps/heap_counter.hpp"
#include "apps/isolated_call.hpp"
#include "apps/size_fit.hpp"
#include "geometry/input_error.hpp"
#include "geometry/number_parse.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"
#include "mesh/cgal_triangle_mesher.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/io/mixed_msh_writer.hpp"
#include "mesh/mixed_quality.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/tri_merge.hpp"

namespace quadra::apps {

namespace {

namespace fs = std::filesystem;

/// Every method, in row order (the --method names of quadra mesh, plus Gmsh's two settings).
const std::vector<std::string> kMethods = {"direct",           "tri-merge",    "cgal-triangles",
                                           "gmsh-blossom",     "gmsh-allquad", "gmsh-alg6-blossom",
                                           "gmsh-alg6-allquad"};

/// kMethods as the comma-separated list the messages and --help show.
std::string method_list() {
  std::string out;
  for (const auto& m : kMethods) out += (out.empty() ? "" : ",") + m;
  return out;
}

/// What the user asked for on the command line.
struct BenchArgs {
  std::string polygons;
  std::string quads;
  std::string sizes;
  int repeat = 1;
  std::string format = "md";
  bool with_gmsh = false;
  std::string methods;
  bool matching = false;
  std::string write_meshes;
  std::string output;
  double time_limit = 0.0;  ///< > 0: each run in a child process, stopped after this many seconds
  int threads = 0;          ///< the direct mesher's smoothing threads (0: all cores)
  int gmsh_fit_runs = 4;    ///< with --quads: most Gmsh runs fitting its h to the target count
};

/// How close a fitted Gmsh count must come to the target (relatively) to stop fitting.
constexpr double kGmshFitTolerance = 0.05;

/// A run's figures for the table: plain numbers, so that a run in a child process (--time-limit)
/// sends them back through a pipe as they are.
struct Figures {
  std::uint64_t quads = 0, triangles = 0, invalid = 0;
  double sj_min = std::nan(""), sj_p01 = std::nan(""), sj_mean = std::nan("");
  double eta_mean = std::nan(""), angle_min = std::nan(""), angle_max = std::nan("");
  double irregular_fraction = std::nan("");
  double seconds = 0.0;       ///< wall seconds of the method (reading and writing files excluded)
  double peak_heap_mb = 0.0;  ///< peak heap above the run's start, MB
};

/// One finished row.
struct Row {
  std::string method, polygon;
  double target = 0.0;        ///< target quad count (--quads) or NaN (--sizes)
  double size = 0.0;          ///< element size a; Gmsh's rows: the h it was given
  Figures f;                  ///< quality of the last run; seconds: the median of the repeats
  std::string status = "ok";  ///< ok, or "timeout …" / "error: …" / "crashed: …"
  double direct_ratio = std::nan("");       ///< this method's seconds / direct's seconds
  double direct_throughput = std::nan("");  ///< direct's quads per second / this method's
};

/// Parses "x,y,..." into positive finite numbers, naming the option in errors.
std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string tok;
  while (std::getline(in, tok, ',')) {
    double x = std::nan("");  // stays NaN if tok is not a number
    try {
      x = geometry::parse_number(tok, "");
    } catch (const geometry::InputError&) {
    }
    if (!std::isfinite(x) || x <= 0.0)
      throw geometry::InputError(option + ": '" + tok + "' is not a finite number > 0");
    out.push_back(x);
  }
  if (out.empty()) throw geometry::InputError(option + ": empty list");
  return out;
}

/// The methods to run: --methods (validated) or all, Gmsh's only with --with-gmsh.
std::vector<std::string> chosen_methods(const BenchArgs& args) {
  std::vector<std::string> wanted;
  if (args.methods.empty()) {
    for (const auto& m : kMethods)
      if (args.with_gmsh || m.rfind("gmsh", 0) != 0) wanted.push_back(m);
    return wanted;
  }
  std::stringstream in(args.methods);
  std::string tok;
  while (std::getline(in, tok, ',')) {
    if (std::find(kMethods.begin(), kMethods.end(), tok) == kMethods.end())
      throw geometry::InputError("--methods: unknown method '" + tok + "' (use " + method_list() +
                                 ")");
    if (tok.rfind("gmsh", 0) == 0 && !args.with_gmsh)
      throw geometry::InputError("--methods: " + tok + " needs --with-gmsh");
    wanted.push_back(tok);
  }
  std::vector<std::string> ordered;  // row order is kMethods' order
  for (const auto& m : kMethods)
    if (std::find(wanted.begin(), wanted.end(), m) != wanted.end()) ordered.push_back(m);
  return ordered;
}

/// The polygon files: DIR/*.poly.txt sorted by name, or the one file given.
std::vector<fs::path> polygon_files(const std::string& where) {
  std::error_code ec;
  if (fs::is_regular_file(where, ec)) return {where};
  if (!fs::is_directory(where, ec))
    throw geometry::InputError("--polygons " + where + ": no such file or directory");
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(where)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 9 && name.ends_with(".poly.txt")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw geometry::InputError("--polygons " + where + ": no *.poly.txt files");
  return out;
}

/// A QuadMesh as a MixedMesh without triangles.
mesh::MixedMesh as_mixed(mesh::QuadMesh&& q) {
  mesh::MixedMesh m;
  m.nodes = std::move(q.nodes);
  m.quads = std::move(q.quads);
  m.boundary = std::move(q.boundary);
  return m;
}

/// Gmsh's size h for the element size a when it is not fitted to a count: blossom at h = a;
/// the all-quad subdivision splits every element into 4 (quads) or 3 (triangles), so its coarse
/// size is h = 2a (the rule of the anchor CSV on the square).
double gmsh_default_size(const std::string& method, double a) {
  return method.ends_with("-blossom") ? a : 2.0 * a;
}

/// Runs one method once: the mesh in memory (reading and writing files excluded). a: the
/// element size, for Gmsh its h as given.
mesh::MixedMesh run_method(const std::string& method, const geometry::Polygon& polygon, double a,
                           const BenchArgs& args) {
  const bool matching = args.matching;
  if (method == "direct") {
    mesh::MeshOptions o;
    o.size = a;
    o.threads = args.threads;
    return as_mixed(mesh::mesh_polygon(polygon, o).mesh);
  }
  mesh::TriangleMeshOptions t;
  t.size = a;
  if (method == "tri-merge")
    return mesh::tri_merge_mesh(polygon, t,
                                matching ? mesh::MergeMethod::matching : mesh::MergeMethod::greedy);
  if (method == "cgal-triangles") return mesh::triangulate_polygon(polygon, t);
  if (method == "gmsh-blossom") return gmsh_mesh(polygon, a, GmshSetting::blossom);
  if (method == "gmsh-allquad") return gmsh_mesh(polygon, a, GmshSetting::allquad);
  if (method == "gmsh-alg6-blossom") return gmsh_mesh(polygon, a, GmshSetting::alg6_blossom);
  if (method == "gmsh-alg6-allquad") return gmsh_mesh(polygon, a, GmshSetting::alg6_allquad);
  throw std::logic_error("run_method: unknown method " + method);  // chosen_methods validates
}

/// The table's figures of a mesh.
Figures figures_of(const mesh::MixedMesh& m) {
  const mesh::MixedQualityReport q = mesh::mixed_mesh_quality(m);
  const auto& qq = q.quads;
  Figures f;
  f.quads = qq.quads;
  f.triangles = q.triangles;
  f.invalid = q.invalid;
  f.sj_min = qq.scaled_jacobian.min;
  f.sj_p01 = qq.scaled_jacobian.p01;
  f.sj_mean = qq.scaled_jacobian.mean;
  f.eta_mean = qq.eta.mean;
  f.angle_min = qq.min_angle.min;
  f.angle_max = qq.max_angle.max;
  f.irregular_fraction = q.irregular_fraction;
  return f;
}

/// One run of a method: its seconds, peak heap and element counts, and, when last is set, the
/// quality figures and (if mesh_file is not empty) the mesh written there.
Figures run_once(const std::string& method, const geometry::Polygon& polygon, double a,
                 const BenchArgs& args, bool last, const fs::path& mesh_file) {
  const std::ptrdiff_t before = heap_live_bytes();
  heap_reset_peak();
  const auto start = std::chrono::steady_clock::now();
  const mesh::MixedMesh m = run_method(method, polygon, a, args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double peak_mb = double(heap_peak_bytes() - before) / 1048576.0;
  Figures f = last ? figures_of(m) : Figures{};
  f.quads = m.quads.size();
  f.triangles = m.triangles.size();
  f.seconds = seconds;
  f.peak_heap_mb = peak_mb;
  if (last && !mesh_file.empty()) mesh::write_msh(mesh_file, m);
  return f;
}

/// run_once, its failure caught: in this process, or with --time-limit > 0 in a child process
/// killed after that many wall seconds (a hung or crashing mesher then costs one row, not the
/// table). Returns the figures, or the reason there are none.
std::pair<Figures, std::string> run_guarded(const std::string& method,
                                            const geometry::Polygon& polygon, double a,
                                            const BenchArgs& args, bool last,
                                            const fs::path& mesh_file) {
  const double time_limit = args.time_limit;
  if (time_limit <= 0.0) {
    try {
      return {run_once(method, polygon, a, args, last, mesh_file), "ok"};
    } catch (const std::exception& e) {
      return {Figures{}, std::string("error: ") + e.what()};
    }
  }
  const ChildOutcome c = run_in_child(
      [&] {
        try {
          const Figures f = run_once(method, polygon, a, args, last, mesh_file);
          return "F" + std::string(reinterpret_cast<const char*>(&f), sizeof f);
        } catch (const std::exception& e) {
          return "E" + std::string(e.what());
        }
      },
      time_limit);
  if (c.kind == ChildOutcome::Kind::timed_out) {
    std::ostringstream s;
    s << "timeout: stopped after " << time_limit << " s (--time-limit)";
    return {Figures{}, s.str()};
  }
  if (c.kind == ChildOutcome::Kind::died) return {Figures{}, "crashed: the run " + c.how};
  if (c.payload.size() == 1 + sizeof(Figures) && c.payload[0] == 'F') {
    Figures f;
    std::memcpy(&f, c.payload.data() + 1, sizeof f);
    return {f, "ok"};
  }
  return {Figures{},
          "error: " + (c.payload.empty() ? std::string("no result") : c.payload.substr(1))};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A number for the table: fixed digits, "–" for NaN.
std::string num(double x, int digits) {
  if (std::isnan(x)) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

/// Gmsh's h for a row: with a target count (--quads) and --gmsh-fit-runs > 0, fitted so that
/// its quad count comes within kGmshFitTolerance of the target (each fitting run is a full,
/// untimed run under the same guard as the timed ones; the closest one wins), else
/// gmsh_default_size. Says on stderr what was fitted. When the first fitting run fails (a
/// timeout, a crash), its status comes back too: the row is that, without a timed run.
std::pair<double, std::string> gmsh_size(const std::string& method, const std::string& name,
                                         const geometry::Polygon& polygon, double a, double target,
                                         const BenchArgs& args) {
  const double h0 = gmsh_default_size(method, a);
  if (std::isnan(target) || args.gmsh_fit_runs <= 0) return {h0, "ok"};
  std::string first_status, failure;  // the first run's status; a later run's failure
  const SizeFit fit = fit_size_to_count(h0, target, args.gmsh_fit_runs, kGmshFitTolerance,
                                        [&](double h) -> std::optional<std::uint64_t> {
                                          const auto [f, status] =
                                              run_guarded(method, polygon, h, args, false, {});
                                          if (first_status.empty()) first_status = status;
                                          if (status != "ok") {
                                            failure = status;
                                            return std::nullopt;
                                          }
                                          return f.quads;
                                        });
  if (fit.count > 0)
    std::cerr << "quadra bench: " << method << " on " << name << ": h = " << fit.size << " gives "
              << fit.count << " quads for " << num(target, 0) << " (" << fit.runs
              << (fit.runs == 1 ? " run" : " runs") << (fit.within ? "" : ", the closest")
              << (failure.empty() ? "" : "; the last fitting run: " + failure) << ")\n";
  return {fit.size, fit.count > 0 ? "ok" : first_status};
}

/// The columns of a row, in header order (the figures empty when the run failed).
std::vector<std::string> cells(const Row& r, bool csv) {
  const Figures& f = r.f;
  const int d = csv ? 6 : 3;
  std::vector<std::string> out = {r.method, r.polygon, std::isnan(r.target) ? "" : num(r.target, 0),
                                  csv ? num(r.size, 9) : num(r.size, 5)};
  if (r.status == "ok") {
    const std::vector<std::string> figures = {std::to_string(f.quads + f.triangles),
                                              std::to_string(f.quads),
                                              std::to_string(f.triangles),
                                              std::to_string(f.invalid),
                                              num(f.sj_min, d),
                                              num(f.sj_p01, d),
                                              num(f.sj_mean, d),
                                              num(f.eta_mean, d),
                                              num(f.angle_min, csv ? 4 : 1),
                                              num(f.angle_max, csv ? 4 : 1),
                                              num(f.irregular_fraction, d),
                                              num(f.seconds, csv ? 6 : 3),
                                              num(f.peak_heap_mb, csv ? 4 : 1),
                                              num(r.direct_ratio, 2),
                                              num(r.direct_throughput, 2)};
    out.insert(out.end(), figures.begin(), figures.end());
  } else {
    out.resize(out.size() + 15);
  }
  // A CSV cell holds no comma or quote: the reason is written with semicolons and apostrophes.
  std::string status = r.status;
  if (csv) std::replace(status.begin(), status.end(), ',', ';');
  if (csv) std::replace(status.begin(), status.end(), '"', '\'');
  if (!csv) std::replace(status.begin(), status.end(), '|', '/');
  out.push_back(status);
  return out;
}

const std::vector<std::string> kHeader = {"method",
                                          "polygon",
                                          "target_quads",
                                          "size",
                                          "elements",
                                          "quads",
                                          "triangles",
                                          "invalid",
                                          "sj_min",
                                          "sj_p01",
                                          "sj_mean",
                                          "eta_mean",
                                          "angle_min",
                                          "angle_max",
                                          "irregular_fraction",
                                          "seconds",
                                          "peak_heap_mb",
                                          "direct_speedup",
                                          "direct_throughput",
                                          "status"};

void print(std::ostream& out, const std::vector<Row>& rows, bool csv) {
  if (csv) {
    for (std::size_t i = 0; i < kHeader.size(); ++i) out << (i ? "," : "") << kHeader[i];
    out << "\n";
    for (const Row& r : rows) {
      const auto c = cells(r, true);
      for (std::size_t i = 0; i < c.size(); ++i) out << (i ? "," : "") << c[i];
      out << "\n";
    }
    return;
  }
  out << "|";
  for (const auto& h : kHeader) out << " " << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < kHeader.size(); ++i) out << (i < 2 ? "---|" : "---:|");
  out << "\n";
  for (const Row& r : rows) {
    out << "|";
    for (const auto& c : cells(r, false)) out << " " << c << " |";
    out << "\n";
  }
}

int run_bench(const BenchArgs& args) {
  const bool gmsh_hidden = std::getenv("QUADRA_NO_GMSH") != nullptr;
  if (args.with_gmsh && (!gmsh_available() || gmsh_hidden))
    throw geometry::InputError(
        "--with-gmsh: this quadra was built without Gmsh's C++ API (install libgmsh-dev, "
        "re-run cmake and rebuild)");
  if (args.repeat < 1)
    throw geometry::InputError("--repeat: must be >= 1, got " + std::to_string(args.repeat));
  if (args.matching && args.methods.find("tri-merge") == std::string::npos && !args.methods.empty())
    throw geometry::InputError("--matching: applies to tri-merge, which --methods leaves out");
  if (args.threads < 0)
    throw geometry::InputError("--threads: must be >= 0 (0: all cores), got " +
                               std::to_string(args.threads));
  if (!(args.time_limit >= 0.0) || !std::isfinite(args.time_limit))
    throw geometry::InputError("--time-limit: must be a number of seconds >= 0");
  const std::vector<std::string> methods = chosen_methods(args);
  // Gmsh's one-time initialization happens here, outside every timed run (and before any
  // child process of --time-limit, which then inherits it).
  if (args.with_gmsh) (void)gmsh_version();
  const bool by_quads = !args.quads.empty();
  const std::vector<double> targets =
      by_quads ? parse_list(args.quads, "--quads") : parse_list(args.sizes, "--sizes");
  const std::vector<fs::path> files = polygon_files(args.polygons);
  std::vector<std::pair<std::string, geometry::Polygon>> polygons;
  for (const fs::path& f : files) {
    std::string name = f.filename().string();
    if (name.ends_with(".poly.txt")) name.resize(name.size() - 9);
    polygons.emplace_back(name, geometry::load_polygon(f.string()));
  }
  if (!args.write_meshes.empty()) fs::create_directories(args.write_meshes);

  const bool tty = isatty(STDERR_FILENO) != 0;
  std::vector<Row> rows;
  for (const auto& [name, polygon] : polygons) {
    const double area = std::abs(geometry::signed_area(polygon));
    for (double target : targets) {
      const double a = by_quads ? std::sqrt(area / target) : target;
      const std::size_t first = rows.size();
      for (const std::string& method : methods) {
        if (tty)
          std::cerr << "\rquadra bench: " << name << " " << method << "...        " << std::flush;
        const double target_or_nan = by_quads ? target : std::nan("");
        const auto [size, status] = method.starts_with("gmsh")
                                        ? gmsh_size(method, name, polygon, a, target_or_nan, args)
                                        : std::pair<double, std::string>{a, "ok"};
        Row row{method, name, target_or_nan, size, {}, status, std::nan(""), std::nan("")};
        fs::path mesh_file;
        if (!args.write_meshes.empty()) {
          std::ostringstream file;
          file << name << "-" << (by_quads ? num(target, 0) : num(a, 6)) << "-" << method << ".msh";
          mesh_file = fs::path(args.write_meshes) / file.str();
        }
        std::vector<double> seconds;
        double peak_mb = 0.0;
        for (int k = 0; k < args.repeat && row.status == "ok"; ++k) {
          const bool last = k + 1 == args.repeat;
          auto [f, status] = run_guarded(method, polygon, size, args, last, mesh_file);
          row.status = status;
          seconds.push_back(f.seconds);
          peak_mb = std::max(peak_mb, f.peak_heap_mb);
          if (last) row.f = f;
        }
        row.f.seconds = seconds.empty() ? 0.0 : median(seconds);
        row.f.peak_heap_mb = peak_mb;
        rows.push_back(std::move(row));
      }
      for (std::size_t i = first; i < rows.size(); ++i)
        for (std::size_t j = first; j < rows.size(); ++j)
          if (rows[j].method == "direct" && rows[i].status == "ok" && rows[j].status == "ok") {
            rows[i].direct_ratio = rows[i].f.seconds / rows[j].f.seconds;
            // No quads (CGAL's triangles): no throughput to compare, an empty cell.
            if (rows[i].f.quads > 0)
              rows[i].direct_throughput = (double(rows[j].f.quads) / rows[j].f.seconds) /
                                          (double(rows[i].f.quads) / rows[i].f.seconds);
          }
    }
  }
  if (tty) std::cerr << "\r" << std::string(60, ' ') << "\r";
  if (args.output.empty()) {
    print(std::cout, rows, args.format == "csv");
  } else {
    mesh::io::write_file_atomically(
        args.output, [&](std::ostream& out) { print(out, rows, args.format == "csv"); });
    std::cout << args.output << ": " << rows.size() << " rows\n";
  }
  // A run stopped at --time-limit is a measurement (the method is that slow); a run that failed
  // is not, and makes the exit status 1 once the table is out.
  int failed = 0;
  for (const Row& r : rows) {
    if (r.status == "ok") continue;
    std::cerr << "quadra bench: " << r.method << " on " << r.polygon << " at a = " << r.size << ": "
              << r.status << "\n";
    failed += r.status.starts_with("timeout") ? 0 : 1;
  }
  return failed ? 1 : 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench", "Direct mesher vs tri-merge vs CGAL triangles vs Gmsh: quality and speed table");
  cmd->add_option("--polygons", args->polygons, "Folder of *.poly.txt files (or one file)")
      ->required();
  auto* quads = cmd->add_option("--quads", args->quads,
                                "Target quad counts N,...: size a = sqrt(area / N) per polygon");
  auto* sizes = cmd->add_option("--sizes", args->sizes, "Element sizes a,... (polygon units)");
  quads->excludes(sizes);
  cmd->add_option("--repeat", args->repeat, "Runs per method; seconds are the median (default 1)");
  cmd->add_option("--format", args->format, "md (default) or csv")
      ->check(CLI::IsMember({"md", "csv"}));
  cmd->add_flag("--with-gmsh", args->with_gmsh,
                "Also run Gmsh: frontal-quad (8) + Blossom, the same + all-quad subdivision "
                "(the anchor's two settings), and both on Frontal-Delaunay (6)");
  cmd->add_option("--methods", args->methods, "Only these: " + method_list());
  cmd->add_flag("--matching", args->matching,
                "tri-merge by maximum-weight matching instead of greedily");
  cmd->add_option("--write-meshes", args->write_meshes,
                  "Write each method's last mesh as DIR/POLYGON-TARGET-METHOD.msh");
  cmd->add_option("--time-limit", args->time_limit,
                  "Run each method in a child process, stopped after SECONDS (its row says "
                  "timeout; a crash costs its row only). Default 0: in this process, no limit");
  cmd->add_option("--threads", args->threads,
                  "Smoothing threads of the direct mesher (default 0: all cores; Gmsh runs on 1)");
  cmd->add_option("--gmsh-fit-runs", args->gmsh_fit_runs,
                  "With --quads: Gmsh's h is fitted to the target count (within 5%) in at most "
                  "this many untimed runs before the timed ones (default 4; 0: h = a for "
                  "blossom, 2a for all-quad)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("-o,--output", args->output, "Write the table here (default: stdout)");
  cmd->callback([args, quads, sizes, &action] {
    if (quads->count() == 0 && sizes->count() == 0)
      throw CLI::ValidationError("--quads/--sizes", "one of them is required");
    action = [args] { return run_bench(*args); };
  });
}

}  // namespace quadra::apps
