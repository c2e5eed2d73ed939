// Mesh pictures with cairo: one drawing function, SVG / PNG / PDF surfaces.
#include "mesh/io/svg_writer.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/input_error.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

constexpr double kLegendWidth = 120.0;

struct Rgb {
  double r, g, b;
};

// Scaled Jacobian colour: <= 0 purple (invalid), 0 red -> 0.5 yellow -> 1 green.
Rgb sj_color(double sj) {
  if (!(sj > 0.0)) return {0.45, 0.0, 0.55};
  const double t = std::min(sj, 1.0);
  if (t < 0.5) return {0.95, 0.2 + 1.5 * t * 0.95, 0.2};
  return {0.95 - 1.5 * (t - 0.5) * 1.3, 0.91 - 0.2 * (t - 0.5), 0.2 + 0.4 * (t - 0.5)};
}

struct Layout {
  double x0 = 0, y1 = 0, scale = 1, margin = 0;
  double width = 1, height = 1;  // surface size
  [[nodiscard]] double X(double x) const { return margin + (x - x0) * scale; }
  [[nodiscard]] double Y(double y) const { return margin + (y1 - y) * scale; }
};

Layout layout(const QuadMesh& mesh, const PictureOptions& o) {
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
  L.margin = o.margin_px;
  L.width =
      std::ceil((x1 - x0) * L.scale + 2 * o.margin_px + (o.color_by_quality ? kLegendWidth : 0.0));
  L.height = std::ceil((y1 - y0) * L.scale + 2 * o.margin_px);
  L.height = std::max(L.height, o.color_by_quality ? 240.0 : 1.0);
  L.width = std::max(L.width, 1.0);
  return L;
}

void draw_legend(cairo_t* cr, const Layout& L) {
  const double x = L.width - kLegendWidth + 20, top = L.margin + 20, h = 160, w = 18;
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

  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11.0);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  auto text = [&](double tx, double ty, const char* s) {
    cairo_move_to(cr, tx, ty);
    cairo_show_text(cr, s);
  };
  text(x - 4, top - 8, "scaled Jacobian");
  text(x + w + 5, top + 4, "1.0");
  text(x + w + 5, top + h / 2 + 4, "0.5");
  text(x + w + 5, top + h + 4, "0.0");
  text(x + w + 5, top + h + 20, "<= 0");
}

void draw(cairo_t* cr, const QuadMesh& mesh, const PictureOptions& o, const Layout& L) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  auto quad_path = [&](const std::array<std::uint32_t, 4>& q) {
    for (int i = 0; i < 4; ++i) {
      const auto& p = mesh.nodes.at(q[i]);
      if (i == 0)
        cairo_move_to(cr, L.X(p.x), L.Y(p.y));
      else
        cairo_line_to(cr, L.X(p.x), L.Y(p.y));
    }
    cairo_close_path(cr);
  };

  // Quads, one fill (one SVG <path>) each.
  std::vector<QuadQuality> qs;
  if (o.color_by_quality) qs = quad_qualities(mesh);
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
    quad_path(mesh.quads[i]);
    if (o.color_by_quality) {
      const Rgb c = sj_color(qs[i].scaled_jacobian);
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
    } else {
      cairo_set_source_rgb(cr, 0.86, 0.91, 0.97);
    }
    cairo_fill(cr);
  }

  // Edges, each once, in one stroke.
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
    const auto& a = mesh.nodes[keys[i] / n];
    const auto& b = mesh.nodes[keys[i] % n];
    cairo_move_to(cr, L.X(a.x), L.Y(a.y));
    cairo_line_to(cr, L.X(b.x), L.Y(b.y));
    if (j - i == 1) once.emplace_back(keys[i] / n, keys[i] % n);
    i = j;
  }
  cairo_set_source_rgb(cr, 0.25, 0.3, 0.4);
  cairo_set_line_width(cr, o.edge_width_px);
  cairo_stroke(cr);

  // Boundary: the tagged segments (or, without any, the edges used by one quad).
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
  cairo_set_line_width(cr, o.boundary_width_px);
  cairo_stroke(cr);

  if (o.color_by_quality) draw_legend(cr, L);
}

cairo_status_t to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void check(cairo_status_t s, const char* what) {
  if (s != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(s));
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
  const Layout L = layout(mesh, options);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      nullptr, &cairo_surface_destroy);
  switch (format) {
    case PictureFormat::kSvg:
      surface.reset(cairo_svg_surface_create_for_stream(to_stream, &out, L.width, L.height));
      break;
    case PictureFormat::kPdf:
      surface.reset(cairo_pdf_surface_create_for_stream(to_stream, &out, L.width, L.height));
      break;
    case PictureFormat::kPng:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(L.width), int(L.height)));
      break;
  }
  check(cairo_surface_status(surface.get()), "cannot create surface");
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                          &cairo_destroy);
    draw(cr.get(), mesh, options, L);
    check(cairo_status(cr.get()), "drawing failed");
  }
  if (format == PictureFormat::kPng) {
    cairo_surface_flush(surface.get());
    check(cairo_surface_write_to_png_stream(surface.get(), to_stream, &out), "PNG write failed");
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "write failed");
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
