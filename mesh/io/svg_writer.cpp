// Mesh pictures with cairo: one drawing function, SVG / PNG / PDF surfaces.
#include "mesh/io/svg_writer.hpp"

#include "mesh/io/cairo_render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/input_error.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/io/colour_map.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

constexpr double kLegendWidth = 120.0;     // quality legend, right of the mesh
constexpr double kColourBarWidth = 140.0;  // field colour bar and its ticks, right of the mesh
constexpr double kTitleHeight = 40.0;      // title band above the drawing
constexpr const char* kFont = "sans-serif";

// Scaled Jacobian colour: <= 0 purple (invalid), 0 red -> 0.5 yellow -> 1 green.
Rgb sj_color(double sj) {
  if (!(sj > 0.0)) return {0.45, 0.0, 0.55};
  const double t = std::min(sj, 1.0);
  if (t < 0.5) return {0.95, 0.2 + 1.5 * t * 0.95, 0.2};
  return {0.95 - 1.5 * (t - 0.5) * 1.3, 0.91 - 0.2 * (t - 0.5), 0.2 + 0.4 * (t - 0.5)};
}

/// Where things go on the surface. Mesh coordinates map to (ox + (x − x0) s, oy + (y1 − y) s).
struct Layout {
  double x0 = 0, y1 = 0, scale = 1, ox = 0, oy = 0;
  double draw_w = 0, draw_h = 0;  // the mesh's drawing, pixels
  double width = 1, height = 1;   // surface size
  [[nodiscard]] double X(double x) const { return ox + (x - x0) * scale; }
  [[nodiscard]] double Y(double y) const { return oy + (y1 - y) * scale; }
};

/// Extra room a picture needs around the mesh.
struct Extras {
  double right = 0.0;       // legend or colour bar
  double top = 0.0;         // title band
  double min_height = 1.0;  // the legend's or bar's own height
};

Layout layout(const QuadMesh& mesh, const PictureOptions& o, const Extras& extra) {
  Layout L;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : mesh.nodes) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  if (mesh.nodes.empty()) x0 = y0 = x1 = y1 = 0.0;
  const double span = std::max(x1 - x0, y1 - y0);
  L.scale = span > 0.0 ? o.size_px / span : 1.0;
  L.x0 = x0;
  L.y1 = y1;
  L.ox = o.margin_px;
  L.oy = o.margin_px + extra.top;
  L.draw_w = (x1 - x0) * L.scale;
  L.draw_h = (y1 - y0) * L.scale;
  L.width = std::max(std::ceil(L.draw_w + 2 * o.margin_px + extra.right), 1.0);
  L.height = std::max(std::ceil(L.draw_h + 2 * o.margin_px + extra.top), extra.min_height);
  return L;
}

void quad_path(cairo_t* cr, const QuadMesh& mesh, const Layout& L,
               const std::array<std::uint32_t, 4>& q) {
  for (int i = 0; i < 4; ++i) {
    const auto& p = mesh.nodes.at(q[i]);
    if (i == 0)
      cairo_move_to(cr, L.X(p.x), L.Y(p.y));
    else
      cairo_line_to(cr, L.X(p.x), L.Y(p.y));
  }
  cairo_close_path(cr);
}

void text_at(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void draw_quality_legend(cairo_t* cr, const Layout& L, double top) {
  const double x = L.width - kLegendWidth + 20, h = 160, w = 18;
  top += 20;
  cairo_pattern_t* grad = cairo_pattern_create_linear(0, top + h, 0, top);
  for (int i = 0; i <= 10; ++i) {
    const Rgb c = sj_color(std::max(i / 10.0, 1e-9));
    cairo_pattern_add_color_stop_rgb(grad, i / 10.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x, top, w, h);
  cairo_set_source(cr, grad);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(grad);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  const Rgb bad = sj_color(0.0);
  cairo_rectangle(cr, x, top + h + 10, w, 12);
  cairo_set_source_rgb(cr, bad.r, bad.g, bad.b);
  cairo_fill(cr);

  font(cr, 11.0);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text_at(cr, x - 4, top - 8, "scaled Jacobian");
  text_at(cr, x + w + 5, top + 4, "1.0");
  text_at(cr, x + w + 5, top + h / 2 + 4, "0.5");
  text_at(cr, x + w + 5, top + h + 4, "0.0");
  text_at(cr, x + w + 5, top + h + 20, "<= 0");
}

/// Quads filled light, or by scaled Jacobian; one fill (one SVG <path>) each.
void fill_quads(cairo_t* cr, const QuadMesh& mesh, const Layout& L, bool by_quality) {
  std::vector<QuadQuality> qs;
  if (by_quality) qs = quad_qualities(mesh);
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    quad_path(cr, mesh, L, mesh.quads[i]);
    if (by_quality) {
      const Rgb c = sj_color(qs[i].scaled_jacobian);
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
    } else {
      cairo_set_source_rgb(cr, 0.86, 0.91, 0.97);
    }
    cairo_fill(cr);
  }
}

/// Every edge once, in one stroke; returns the edges used by one quad (the outline).
std::vector<std::pair<std::uint64_t, std::uint64_t>> stroke_edges(cairo_t* cr, const QuadMesh& mesh,
                                                                  const Layout& L, bool draw) {
  const std::uint64_t n = mesh.nodes.size();
  std::vector<std::uint64_t> keys;
  keys.reserve(4 * mesh.quads.size());
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const std::uint64_t a = q[i], b = q[(i + 1) % 4];
      keys.push_back(std::min(a, b) * n + std::max(a, b));
    }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> once;  // edges used by one quad
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    if (draw) {
      const auto& a = mesh.nodes[keys[i] / n];
      const auto& b = mesh.nodes[keys[i] % n];
      cairo_move_to(cr, L.X(a.x), L.Y(a.y));
      cairo_line_to(cr, L.X(b.x), L.Y(b.y));
    }
    if (j - i == 1) once.emplace_back(keys[i] / n, keys[i] % n);
    i = j;
  }
  if (draw) cairo_stroke(cr);
  return once;
}

/// The boundary: the tagged segments (or, without any, the edges used by one quad).
void stroke_boundary(cairo_t* cr, const QuadMesh& mesh, const Layout& L,
                     std::vector<std::pair<std::uint64_t, std::uint64_t>> once, double width) {
  if (!mesh.boundary.empty()) {
    once.clear();
    for (const auto& s : mesh.boundary) once.emplace_back(s.a, s.b);
  }
  for (const auto& [ia, ib] : once) {
    const auto& a = mesh.nodes.at(ia);
    const auto& b = mesh.nodes.at(ib);
    cairo_move_to(cr, L.X(a.x), L.Y(a.y));
    cairo_line_to(cr, L.X(b.x), L.Y(b.y));
  }
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.15);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void draw_mesh(cairo_t* cr, const QuadMesh& mesh, const PictureOptions& o, const Layout& L) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  fill_quads(cr, mesh, L, o.color_by_quality);
  cairo_set_source_rgb(cr, 0.25, 0.3, 0.4);
  cairo_set_line_width(cr, o.edge_width_px);
  auto once = stroke_edges(cr, mesh, L, true);
  stroke_boundary(cr, mesh, L, std::move(once), o.boundary_width_px);
  if (o.color_by_quality) draw_quality_legend(cr, L, L.oy);
}

// ---- Field pictures ----------------------------------------------------------------------

/// The field's range used for colours.
struct Range {
  double lo = 0.0, hi = 1.0;
  [[nodiscard]] double t(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }
};

/// A value with `digits` decimals, without "-0".
std::string format_value(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

/// Decimals for labels: the fewest that write every level exactly (for "nice" levels), else
/// enough to tell levels spacing apart to 1/10 of the spacing.
int label_digits(std::vector<double> levels, double fallback_span) {
  std::sort(levels.begin(), levels.end());
  for (int d = 0; d <= 4; ++d) {
    bool exact = !levels.empty();
    for (const double v : levels)
      exact =
          exact && std::abs(std::stod(format_value(v, d)) - v) <= 1e-9 * std::max(1.0, std::abs(v));
    if (exact) return d;
  }
  double spacing = fallback_span / 10.0;
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (levels[i] > levels[i - 1]) spacing = std::min(spacing, levels[i] - levels[i - 1]);
  if (!(spacing > 0.0)) return 2;
  return std::clamp(int(std::ceil(-std::log10(spacing))) + 1, 0, 6);
}

/// The quads as Coons patches coloured at their corners; a quad larger than ~12 px is split into
/// s × s sub-patches at its bilinear map, so the colours follow the bilinear interpolant.
cairo_pattern_t* field_pattern(const QuadMesh& mesh, const std::vector<double>& values,
                               const Range& range, const Layout& L) {
  cairo_pattern_t* pattern = cairo_pattern_create_mesh();
  for (const auto& q : mesh.quads) {
    geometry::Point2 c[4];
    double f[4];
    double side = 0.0;
    for (int i = 0; i < 4; ++i) {
      c[i] = mesh.nodes[q[i]];
      f[i] = values[q[i]];
    }
    for (int i = 0; i < 4; ++i)
      side = std::max(side, std::hypot(c[(i + 1) % 4].x - c[i].x, c[(i + 1) % 4].y - c[i].y));
    const int s = std::clamp(int(std::ceil(side * L.scale / 12.0)), 1, 8);
    const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        cairo_mesh_pattern_begin_patch(pattern);
        for (int k = 0; k < 4; ++k) {
          const double u = double(i + di[k]) / s, w = double(j + dj[k]) / s;
          const double n[4] = {(1 - u) * (1 - w), u * (1 - w), u * w, (1 - u) * w};
          double x = 0, y = 0, v = 0;
          for (int m = 0; m < 4; ++m) {
            x += n[m] * c[m].x;
            y += n[m] * c[m].y;
            v += n[m] * f[m];
          }
          if (k == 0)
            cairo_mesh_pattern_move_to(pattern, L.X(x), L.Y(y));
          else
            cairo_mesh_pattern_line_to(pattern, L.X(x), L.Y(y));
          const Rgb col = viridis(range.t(v));
          cairo_mesh_pattern_set_corner_color_rgb(pattern, k, col.r, col.g, col.b);
        }
        cairo_mesh_pattern_end_patch(pattern);
      }
  }
  return pattern;
}

/// Fills the mesh with the field. cairo's SVG surface has no mesh gradients (it would turn the
/// whole picture into one bitmap), so there the colour map alone is drawn into an image at the
/// picture's resolution and placed under the vector lines and text.
void fill_field(cairo_t* cr, const QuadMesh& mesh, const std::vector<double>& values,
                const Range& range, const Layout& L, bool as_image) {
  cairo_pattern_t* pattern = field_pattern(mesh, values, range, L);
  if (!as_image) {
    cairo_set_source(cr, pattern);
    for (const auto& q : mesh.quads) quad_path(cr, mesh, L, q);
    cairo_fill(cr);
    cairo_pattern_destroy(pattern);
    return;
  }
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(L.width), int(L.height));
  cairo_t* ic = cairo_create(image);
  cairo_set_source(ic, pattern);
  for (const auto& q : mesh.quads) quad_path(ic, mesh, L, q);
  cairo_fill(ic);
  cairo_destroy(ic);
  cairo_pattern_destroy(pattern);
  cairo_set_source_surface(cr, image, 0, 0);
  cairo_paint(cr);
  cairo_surface_destroy(image);
}

/// Nice tick positions (1, 2, 5 × 10^n) over [lo, hi], about `want` of them, and their decimals.
std::vector<double> nice_ticks(double lo, double hi, int want, int& digits) {
  std::vector<double> ticks;
  digits = 0;
  if (!(hi > lo)) {
    ticks.push_back(lo);
    digits = 2;
    return ticks;
  }
  const double raw = (hi - lo) / want;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  digits = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

void draw_colour_bar(cairo_t* cr, const Layout& L, const FieldPicture& field, const Range& range) {
  const double x = L.ox + L.draw_w + 36, w = 22;
  const double top = L.oy + 34;
  const double h = std::clamp(L.draw_h - 40.0, 180.0, 420.0);
  auto Yv = [&](double v) { return top + h - range.t(v) * h; };
  cairo_pattern_t* grad = cairo_pattern_create_linear(0, top + h, 0, top);
  for (int i = 0; i <= 64; ++i) {
    const Rgb c = viridis(i / 64.0);
    cairo_pattern_add_color_stop_rgb(grad, i / 64.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x, top, w, h);
  cairo_set_source(cr, grad);
  cairo_fill(cr);
  cairo_pattern_destroy(grad);
  // Isotherm levels across the bar.
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.0);
  for (const double v : field.levels) {
    if (v < range.lo || v > range.hi) continue;
    cairo_move_to(cr, x, Yv(v));
    cairo_line_to(cr, x + w, Yv(v));
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, x, top, w, h);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_stroke(cr);
  // Ticks and their values.
  int digits = 0;
  const auto ticks = nice_ticks(range.lo, range.hi, 6, digits);
  font(cr, 13.0);
  cairo_text_extents_t ext;
  for (const double v : ticks) {
    const double y = Yv(v);
    cairo_move_to(cr, x + w, y);
    cairo_line_to(cr, x + w + 5, y);
    cairo_stroke(cr);
    const std::string s = format_value(v, digits);
    cairo_text_extents(cr, s.c_str(), &ext);
    text_at(cr, x + w + 8, y - ext.y_bearing / 2, s);
  }
  font(cr, 15.0, true);
  cairo_text_extents(cr, field.name.c_str(), &ext);
  text_at(cr, x + w / 2 - ext.width / 2 - ext.x_bearing, top - 12, field.name);
}

/// The polylines, dark, in one stroke.
void stroke_lines(cairo_t* cr, const std::vector<PictureLine>& lines, const Layout& L) {
  for (const auto& line : lines) {
    if (line.points.size() < 2) continue;
    cairo_move_to(cr, L.X(line.points[0].x), L.Y(line.points[0].y));
    for (std::size_t i = 1; i < line.points.size(); ++i)
      cairo_line_to(cr, L.X(line.points[i].x), L.Y(line.points[i].y));
    if (line.closed) cairo_close_path(cr);
  }
  cairo_set_source_rgba(cr, 0.08, 0.08, 0.08, 0.9);
  cairo_set_line_width(cr, 1.3);
  cairo_stroke(cr);
}

/// Value labels along the lines: one per ~450 px of line, where the line is nearly straight over
/// the label's width, not overlapping another label; white halo under dark text.
void label_lines(cairo_t* cr, const std::vector<PictureLine>& lines, int digits, const Layout& L) {
  struct Placed {
    double x, y, r;
  };
  std::vector<Placed> placed;
  font(cr, 14.0, true);
  for (const auto& line : lines) {
    const std::size_t n = line.points.size();
    if (n < 2) continue;
    std::vector<std::pair<double, double>> px;
    for (const auto& p : line.points) px.emplace_back(L.X(p.x), L.Y(p.y));
    if (line.closed) px.push_back(px.front());
    std::vector<double> arc(px.size(), 0.0);
    for (std::size_t i = 1; i < px.size(); ++i)
      arc[i] =
          arc[i - 1] + std::hypot(px[i].first - px[i - 1].first, px[i].second - px[i - 1].second);
    const double total = arc.back();
    const std::string text = format_value(line.value, digits);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, text.c_str(), &ext);
    const double w = ext.width + 6;
    if (total < 2.5 * w) continue;
    auto point_at = [&](double s) {
      s = std::clamp(s, 0.0, total);
      const std::size_t i = std::min<std::size_t>(
          std::upper_bound(arc.begin(), arc.end(), s) - arc.begin(), arc.size() - 1);
      const std::size_t a = i == 0 ? 0 : i - 1;
      const double seg = arc[i] - arc[a];
      const double u = seg > 0 ? (s - arc[a]) / seg : 0.0;
      return std::make_pair(px[a].first + u * (px[i].first - px[a].first),
                            px[a].second + u * (px[i].second - px[a].second));
    };
    const int count = std::max(1, int(total / 450.0));
    for (int k = 0; k < count; ++k) {
      for (const double shift : {0.0, 0.15, -0.15, 0.3, -0.3}) {
        const double s = (k + 0.5 + shift) * total / count;
        if (s - w / 2 < 0 || s + w / 2 > total) continue;
        const auto [cx, cy] = point_at(s);
        const auto [ax, ay] = point_at(s - w / 2);
        const auto [bx, by] = point_at(s + w / 2);
        const double chord = std::hypot(bx - ax, by - ay);
        if (chord < 0.9 * w) continue;  // too curved under the label
        const double r = w / 2 + 6;
        if (cx - r < 0 || cx + r > L.width || cy - r < 0 || cy + r > L.height) continue;
        bool free = true;
        for (const auto& p : placed) free = free && std::hypot(p.x - cx, p.y - cy) > p.r + r;
        if (!free) continue;
        double angle = std::atan2(by - ay, bx - ax);
        if (angle > M_PI / 2) angle -= M_PI;
        if (angle < -M_PI / 2) angle += M_PI;
        cairo_save(cr);
        cairo_translate(cr, cx, cy);
        cairo_rotate(cr, angle);
        cairo_move_to(cr, -ext.width / 2 - ext.x_bearing, -ext.y_bearing / 2 - 0.5);
        cairo_text_path(cr, text.c_str());
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_line_width(cr, 3.5);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        cairo_stroke_preserve(cr);
        cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
        cairo_fill(cr);
        cairo_restore(cr);
        placed.push_back({cx, cy, r});
        break;
      }
    }
  }
}

void draw_field_picture(cairo_t* cr, const QuadMesh& mesh, const FieldPicture& field,
                        const PictureOptions& o, const Layout& L, bool field_as_image) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  Range range;
  if (!field.values.empty()) {
    const auto [lo, hi] = std::minmax_element(field.values.begin(), field.values.end());
    range = {*lo, *hi};
  }
  if (o.color_by_quality)
    fill_quads(cr, mesh, L, true);
  else
    fill_field(cr, mesh, field.values, range, L, field_as_image);
  cairo_set_source_rgba(cr, 0.1, 0.1, 0.15, 0.35);
  cairo_set_line_width(cr, std::min(o.edge_width_px, 0.5));
  auto once = stroke_edges(cr, mesh, L, field.show_mesh);
  stroke_lines(cr, field.lines, L);
  stroke_boundary(cr, mesh, L, std::move(once), o.boundary_width_px);
  std::vector<double> levels = field.levels;
  if (levels.empty())
    for (const auto& l : field.lines) levels.push_back(l.value);
  label_lines(cr, field.lines, label_digits(levels, range.hi - range.lo), L);
  if (o.color_by_quality)
    draw_quality_legend(cr, L, L.oy);
  else
    draw_colour_bar(cr, L, field, range);
  if (!field.title.empty()) {
    font(cr, 16.0, true);
    cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
    text_at(cr, o.margin_px, o.margin_px + 18, field.title);
  }
}

/// Creates the surface for format, runs draw on it, writes the result to out.
void render(std::ostream& out, PictureFormat format, const Layout& L,
            const std::function<void(cairo_t*)>& draw) {
  render_picture(out, format, L.width, L.height, draw);
}

}  // namespace

PictureFormat picture_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".svg") return PictureFormat::kSvg;
  if (ext == ".png") return PictureFormat::kPng;
  if (ext == ".pdf") return PictureFormat::kPdf;
  throw geometry::InputError(path.string() +
                             ": unknown picture format (use a .svg, .png or .pdf file name)");
}

void write_mesh_picture(std::ostream& out, PictureFormat format, const QuadMesh& mesh,
                        const PictureOptions& options) {
  Extras extra;
  if (options.color_by_quality) extra = {kLegendWidth, 0.0, 240.0};
  const Layout L = layout(mesh, options, extra);
  render(out, format, L, [&](cairo_t* cr) { draw_mesh(cr, mesh, options, L); });
}

void write_field_picture(std::ostream& out, PictureFormat format, const QuadMesh& mesh,
                         const FieldPicture& field, const PictureOptions& options) {
  if (field.values.size() != mesh.nodes.size())
    throw std::invalid_argument("write_field_picture: " + std::to_string(field.values.size()) +
                                " values for " + std::to_string(mesh.nodes.size()) + " nodes");
  Extras extra;
  extra.top = field.title.empty() ? 0.0 : kTitleHeight;
  extra.right = options.color_by_quality ? kLegendWidth : kColourBarWidth;
  extra.min_height = extra.top + options.margin_px + (options.color_by_quality ? 240.0 : 260.0);
  const Layout L = layout(mesh, options, extra);
  render(out, format, L, [&](cairo_t* cr) {
    draw_field_picture(cr, mesh, field, options, L, format == PictureFormat::kSvg);
  });
}

void write_field_picture(const std::filesystem::path& path, const QuadMesh& mesh,
                         const FieldPicture& field, const PictureOptions& options) {
  const PictureFormat format = picture_format(path);
  io::write_file_atomically(
      path, [&](std::ostream& out) { write_field_picture(out, format, mesh, field, options); });
}

void write_mesh_picture(const std::filesystem::path& path, const QuadMesh& mesh,
                        const PictureOptions& options) {
  const PictureFormat format = picture_format(path);
  io::write_file_atomically(
      path, [&](std::ostream& out) { write_mesh_picture(out, format, mesh, options); });
}

void write_svg(const std::filesystem::path& path, const QuadMesh& mesh,
               const PictureOptions& options) {
  io::write_file_atomically(path, [&](std::ostream& out) {
    write_mesh_picture(out, PictureFormat::kSvg, mesh, options);
  });
}

}  // namespace quadra::mesh
