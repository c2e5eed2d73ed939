// Sweep pictures with cairo (the approach of mesh/io/svg_writer.cpp: one drawing function,
// SVG or PNG surface, written through a temporary file).
#include "apps/plot_sweep.hpp"

#include "mesh/io/cairo_render.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/input_error.hpp"
#include "mesh/io/atomic_file.hpp"

namespace quadra::apps {
namespace {

constexpr double kPanelW = 230, kPanelH = 150, kMargin = 50, kGap = 30;
constexpr int kFigures = 5;
const char* kFigureNames[kFigures] = {"sj_min", "sj_p01", "sj_mean", "eta_mean", "irregular"};
const char* kWeightNames[4] = {"c1 angle", "c2 length", "c3 misfit", "c4 balance"};

double figure(const SweepRow& r, int f) {
  switch (f) {
    case 0:
      return r.sj_min;
    case 1:
      return r.sj_p01;
    case 2:
      return r.sj_mean;
    case 3:
      return r.eta_mean;
    default:
      return r.irregular_fraction;
  }
}

struct Rgb {
  double r, g, b;
};
Rgb palette(std::size_t i) {
  static const Rgb c[] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},  {0.17, 0.63, 0.17},
                          {0.84, 0.15, 0.16}, {0.58, 0.4, 0.74}, {0.55, 0.34, 0.29},
                          {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},   {0.74, 0.74, 0.13},
                          {0.09, 0.75, 0.81}, {0.3, 0.3, 0.8},   {0.6, 0.1, 0.4},
                          {0.1, 0.4, 0.3}};
  return c[i % (sizeof c / sizeof c[0])];
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size = 10) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

/// A panel's data-to-pixel mapping with a frame and min/max tick labels.
struct Panel {
  double x0, y0, w, h, xmin, xmax, ymin, ymax;
  [[nodiscard]] double X(double x) const {
    return x0 + (xmax > xmin ? (x - xmin) / (xmax - xmin) : 0.5) * w;
  }
  [[nodiscard]] double Y(double y) const {
    return y0 + h - (ymax > ymin ? (y - ymin) / (ymax - ymin) : 0.5) * h;
  }
  void frame(cairo_t* cr, const std::string& title) const {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x0, y0, w, h);
    cairo_stroke(cr);
    text(cr, x0, y0 - 5, title, 11);
    text(cr, x0, y0 + h + 12, label(xmin), 9);
    text(cr, x0 + w - 20, y0 + h + 12, label(xmax), 9);
    text(cr, x0 - 40, y0 + h, label(ymin), 9);
    text(cr, x0 - 40, y0 + 9, label(ymax), 9);
  }
};

void range(const std::vector<double>& v, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (lo > hi) lo = 0, hi = 1;
  if (lo == hi) lo -= 0.5 * std::max(std::abs(lo), 1e-3), hi += 0.5 * std::max(std::abs(hi), 1e-3);
}

void draw(cairo_t* cr, const std::vector<SweepRow>& rows, double width, double height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  std::vector<std::string> polys;
  for (const auto& r : rows)
    if (std::find(polys.begin(), polys.end(), r.polygon) == polys.end()) polys.push_back(r.polygon);
  // Marginal panels: figure f against weight k, one line per polygon (mean over other weights).
  for (int f = 0; f < kFigures; ++f) {
    std::vector<double> all;
    for (const auto& r : rows) all.push_back(figure(r, f));
    double ylo, yhi;
    range(all, ylo, yhi);
    for (int k = 0; k < 4; ++k) {
      std::vector<double> ws;
      for (const auto& r : rows) ws.push_back(r.weights[k]);
      double xlo, xhi;
      range(ws, xlo, xhi);
      const Panel p{kMargin + k * (kPanelW + kGap + 20),
                    kMargin + f * (kPanelH + kGap),
                    kPanelW,
                    kPanelH,
                    xlo,
                    xhi,
                    ylo,
                    yhi};
      p.frame(cr, std::string(kFigureNames[f]) + " vs " + kWeightNames[k]);
      for (std::size_t pi = 0; pi < polys.size(); ++pi) {
        std::map<double, std::pair<double, int>> mean;  // weight value -> (sum, count)
        for (const auto& r : rows)
          if (r.polygon == polys[pi] && std::isfinite(figure(r, f))) {
            auto& m = mean[r.weights[k]];
            m.first += figure(r, f);
            ++m.second;
          }
        const Rgb c = palette(pi);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_set_line_width(cr, 1.5);
        bool first = true;
        for (const auto& [w, m] : mean) {
          const double x = p.X(w), y = p.Y(m.first / m.second);
          if (first)
            cairo_move_to(cr, x, y);
          else
            cairo_line_to(cr, x, y);
          first = false;
        }
        cairo_stroke(cr);
        for (const auto& [w, m] : mean) {
          cairo_arc(cr, p.X(w), p.Y(m.first / m.second), 2.5, 0, 2 * M_PI);
          cairo_fill(cr);
        }
      }
    }
  }
  // Legend.
  const double lx = kMargin + 4 * (kPanelW + kGap + 20);
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Rgb c = palette(pi);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, lx, kMargin + 16 * pi, 10, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, lx + 14, kMargin + 16 * pi + 9, polys[pi]);
  }
  // Pareto: per weight combination, mean over polygons of irregular share (x) and sj_min (y).
  std::map<std::array<double, 4>, std::array<double, 3>> combo;  // -> (sum irr, sum sj, n)
  for (const auto& r : rows) {
    auto& c = combo[r.weights];
    c[0] += r.irregular_fraction, c[1] += r.sj_min, c[2] += 1;
  }
  std::vector<std::array<double, 4>> keys;
  std::vector<double> xs, ys;
  for (const auto& [w, c] : combo)
    keys.push_back(w), xs.push_back(c[0] / c[2]), ys.push_back(c[1] / c[2]);
  double xlo, xhi, ylo, yhi;
  range(xs, xlo, xhi);
  range(ys, ylo, yhi);
  const double top = kMargin + kFigures * (kPanelH + kGap) + 10;
  const Panel p{kMargin, top, width - 2 * kMargin - 150, height - top - kMargin, xlo, xhi,
                ylo,     yhi};
  p.frame(cr,
          "Pareto front over weight combinations: mean sj_min (up) vs mean irregular share "
          "(left) over the polygons");
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    cairo_arc(cr, p.X(xs[i]), p.Y(ys[i]), 2.5, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  const std::vector<std::size_t> front = pareto_front(xs, ys);
  cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
  cairo_set_line_width(cr, 1.5);
  for (std::size_t j = 0; j < front.size(); ++j) {
    const double x = p.X(xs[front[j]]), y = p.Y(ys[front[j]]);
    if (j == 0)
      cairo_move_to(cr, x, y);
    else
      cairo_line_to(cr, x, y);
  }
  cairo_stroke(cr);
  for (std::size_t i : front) {
    cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
    cairo_arc(cr, p.X(xs[i]), p.Y(ys[i]), 4, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    const auto& w = keys[i];
    text(cr, p.X(xs[i]) + 6, p.Y(ys[i]) - 4,
         label(w[0]) + "," + label(w[1]) + "," + label(w[2]) + "," + label(w[3]), 9);
  }
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < x.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < x.size() && !dominated; ++j)
      dominated = j != i && x[j] <= x[i] && y[j] >= y[i] && (x[j] < x[i] || y[j] > y[i]);
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(),
            [&](std::size_t a, std::size_t b) { return x[a] != x[b] ? x[a] < x[b] : a < b; });
  return front;
}

void plot_sweep(const std::filesystem::path& path, const std::vector<SweepRow>& rows) {
  const std::string ext = path.extension().string();
  if (ext != ".svg" && ext != ".png")
    throw geometry::InputError("--plot " + path.string() + ": use .svg or .png");
  const double width = kMargin * 2 + 4 * (kPanelW + kGap + 20) + 130;
  const double height = kMargin * 2 + kFigures * (kPanelH + kGap) + 330;
  const auto format = ext == ".svg" ? mesh::PictureFormat::kSvg : mesh::PictureFormat::kPng;
  mesh::io::write_file_atomically(path, [&](std::ostream& out) {
    try {
      mesh::render_picture(out, format, width, height,
                           [&](cairo_t* cr) { draw(cr, rows, width, height); });
    } catch (const std::runtime_error& e) {
      throw geometry::InputError("--plot " + path.string() + ": " + e.what());
    }
  });
}

}  // namespace quadra::apps
