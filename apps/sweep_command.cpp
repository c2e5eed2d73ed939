// quadra sweep POLYGON... -a SIZE --c1 LO:HI:STEP ... -o sweep.csv: the direct mesher on every
// polygon for every combination of splitting cost weights, runs in parallel, one CSV row each.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/plot_sweep.hpp"
#include "geometry/input_error.hpp"
#include "geometry/number_parse.hpp"
#include "geometry/polygon_io.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::apps {

namespace {

/// What the user asked for on the command line.
struct SweepArgs {
  std::vector<std::string> polygons;
  double size = 0.0;
  std::string c[4] = {"1", "0.25", "0.5", "0.5"};
  unsigned threads = 0;
  std::string output;
  std::string plot;
};

/// Values of "LO:HI:STEP" (both ends included) or of a single number "X".
std::vector<double> parse_range(const std::string& text, const std::string& option) {
  std::vector<double> parts;
  std::stringstream in(text);
  std::string tok;
  while (std::getline(in, tok, ':')) {
    double x = std::nan("");  // stays NaN if tok is not a number
    try {
      x = geometry::parse_number(tok, "");
    } catch (const geometry::InputError&) {
    }
    if (!std::isfinite(x))
      throw geometry::InputError(option + " " + text + ": '" + tok + "' is not a number");
    parts.push_back(x);
  }
  if (parts.size() == 1) parts = {parts[0], parts[0], 1.0};
  if (parts.size() != 3)
    throw geometry::InputError(option + " " + text + ": expected LO:HI:STEP or one number");
  const double lo = parts[0], hi = parts[1], step = parts[2];
  if (lo < 0.0) throw geometry::InputError(option + " " + text + ": weights must be >= 0");
  if (!(step > 0.0)) throw geometry::InputError(option + " " + text + ": STEP must be > 0");
  if (hi < lo) throw geometry::InputError(option + " " + text + ": empty range (HI < LO)");
  const double count = std::floor((hi - lo) / step + 1e-9);
  if (count > 1000) throw geometry::InputError(option + " " + text + ": more than 1001 values");
  std::vector<double> v;
  for (int i = 0; i <= int(count); ++i) v.push_back(lo + i * step);
  if (hi - v.back() > 1e-9 * std::max(1.0, hi))
    v.push_back(hi);  // HI off the step grid
  else
    v.back() = hi;
  return v;
}

std::string num(double x, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

void write_csv(std::ostream& out, const std::vector<SweepRow>& rows) {
  out << "c1,c2,c3,c4,polygon,quads,invalid,sj_min,sj_p01,sj_mean,eta_min,eta_mean,angle_min,"
         "angle_max,edge_ratio_max,irregular_fraction,seconds,status\n";
  for (const SweepRow& r : rows) {
    out << num(r.weights[0], 10) << "," << num(r.weights[1], 10) << "," << num(r.weights[2], 10)
        << "," << num(r.weights[3], 10) << "," << r.polygon << "," << r.quads << "," << r.invalid;
    for (double x : {r.sj_min, r.sj_p01, r.sj_mean, r.eta_min, r.eta_mean, r.angle_min, r.angle_max,
                     r.edge_ratio_max, r.irregular_fraction, r.seconds})
      out << "," << num(x, 8);
    if (r.error.empty()) {
      out << ",ok\n";
    } else {
      std::string quoted;
      for (const char ch : r.error) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      out << ",\"failed: " << quoted << "\"\n";
    }
  }
}

int run_sweep(const SweepArgs& args) {
  std::vector<double> values[4];
  const char* names[4] = {"--c1", "--c2", "--c3", "--c4"};
  for (int k = 0; k < 4; ++k) values[k] = parse_range(args.c[k], names[k]);
  if (!std::isfinite(args.size) || args.size <= 0.0)
    throw geometry::InputError("-a: element size must be a finite number > 0");
  std::vector<std::pair<std::string, geometry::Polygon>> polygons;
  for (const std::string& p : args.polygons) {
    std::string name = std::filesystem::path(p).filename().string();
    for (const char* ext : {".poly.txt", ".poly", ".geojson", ".json"})
      if (name.ends_with(ext)) {
        name.resize(name.size() - std::string(ext).size());
        break;
      }
    polygons.emplace_back(name, geometry::load_polygon(p));
  }
  // Runs in deterministic order: polygon, then c1, c2, c3, c4.
  std::vector<SweepRow> rows;
  for (const auto& [name, polygon] : polygons)
    for (double c1 : values[0])
      for (double c2 : values[1])
        for (double c3 : values[2])
          for (double c4 : values[3]) {
            SweepRow r;
            r.polygon = name;
            r.weights = {c1, c2, c3, c4};
            rows.push_back(r);
          }
  std::vector<const geometry::Polygon*> polygon_of;
  for (const auto& [name, polygon] : polygons)
    for (std::size_t i = 0; i < rows.size() / polygons.size(); ++i) polygon_of.push_back(&polygon);

  unsigned threads =
      args.threads ? args.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, unsigned(rows.size()));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < rows.size();) {
      try {
        SweepRow& r = rows[i];
        mesh::MeshOptions o;
        o.size = args.size;
        o.weights = {r.weights[0], r.weights[1], r.weights[2], r.weights[3]};
        o.threads = 1;  // the runs are the parallelism here: one thread each
        const auto start = std::chrono::steady_clock::now();
        const mesh::MeshResult m = mesh::mesh_polygon(*polygon_of[i], o);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const mesh::QualityReport q = mesh::mesh_quality(m.mesh);
        r.quads = q.quads;
        r.invalid = q.invalid;
        r.sj_min = q.scaled_jacobian.min;
        r.sj_p01 = q.scaled_jacobian.p01;
        r.sj_mean = q.scaled_jacobian.mean;
        r.eta_min = q.eta.min;
        r.eta_mean = q.eta.mean;
        r.angle_min = q.min_angle.min;
        r.angle_max = q.max_angle.max;
        r.edge_ratio_max = q.edge_ratio.max;
        r.irregular_fraction = q.irregular_fraction;
      } catch (const std::logic_error& e) {
        // A mesher bug on one weight combination: record it and go on with the others, so a
        // sweep still shows everything else; it is reported loudly at the end.
        rows[i].error = e.what();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = rows.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  mesh::io::write_file_atomically(args.output, [&](std::ostream& out) { write_csv(out, rows); });
  // A weight combination with a failed run is left out of the plot entirely: its means over the
  // polygons would otherwise skip the failed polygon and look better than they are.
  std::vector<std::array<double, 4>> failed;
  for (const SweepRow& r : rows)
    if (!r.error.empty()) failed.push_back(r.weights);
  std::vector<SweepRow> meshed;
  for (const SweepRow& r : rows)
    if (std::find(failed.begin(), failed.end(), r.weights) == failed.end()) meshed.push_back(r);
  if (!args.plot.empty()) plot_sweep(args.plot, meshed);
  std::cout << args.output << ": " << rows.size() << " runs (" << polygons.size() << " polygons x "
            << rows.size() / polygons.size() << " weight combinations), " << threads
            << " threads\n";
  if (failed.empty()) return 0;
  for (const SweepRow& r : rows) {
    if (r.error.empty()) continue;
    std::cerr << "quadra: internal error: " << r.polygon << " with weights " << r.weights[0] << ","
              << r.weights[1] << "," << r.weights[2] << "," << r.weights[3] << ": "
              << r.error.substr(0, 200) << "\n";
  }
  std::cerr << "quadra: " << failed.size() << " of " << rows.size()
            << " runs failed (mesher bugs; rows marked \"failed\" in " << args.output
            << "; their weight combinations are left out of the plot)\n";
  return 3;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "Mesh polygons for every combination of splitting cost weights, one CSV row each");
  cmd->add_option("polygons", args->polygons, "Polygon files")->required();
  cmd->add_option("-a,--size", args->size, "Element size a (polygon units)")->required();
  const char* help[4] = {"c1 (angle): LO:HI:STEP, both ends included, or one value (default 1)",
                         "c2 (length), default 0.25", "c3 (segment-count misfit), default 0.5",
                         "c4 (area balance), default 0.5"};
  const char* names[4] = {"--c1", "--c2", "--c3", "--c4"};
  for (int k = 0; k < 4; ++k) cmd->add_option(names[k], args->c[k], help[k]);
  cmd->add_option("--threads", args->threads, "Parallel runs (default: all cores)");
  cmd->add_option("-o,--output", args->output, "CSV file")->required();
  cmd->add_option("--plot", args->plot,
                  "Also draw the sweep (.svg or .png): each figure against each weight, and the "
                  "Pareto front of min scaled Jacobian vs irregular share");
  cmd->callback([args, &action] { action = [args] { return run_sweep(*args); }; });
}

}  // namespace quadra::apps
