// DCEL pictures with cairo: faces by size class, edges, boundary, nodes by kind, title, legend.
#include "mesh/io/dcel_picture.hpp"

#include "mesh/io/cairo_render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/io/atomic_file.hpp"
#include "mesh/io/colour_map.hpp"

namespace quadra::mesh {
namespace {

constexpr double kBandHeight = 52.0;  // title line and legend line above the drawing
constexpr const char* kFont = "sans-serif";

// Light fills by size class (the quads' colour is the mesh pictures' plain fill).
constexpr Rgb kQuadFill{0.86, 0.91, 0.97};
constexpr Rgb kTemplateFill{0.84, 0.94, 0.80};
constexpr Rgb kLargerFill{0.99, 0.89, 0.74};
// Strokes and dots.
constexpr Rgb kEdge{0.25, 0.3, 0.4};
constexpr Rgb kBoundary{0.05, 0.05, 0.15};
constexpr Rgb kInteriorNode{0.85, 0.33, 0.05};

/// Node kinds, as counted by dcel_picture_counts.
enum class NodeKind : std::uint8_t { kNone, kInterior, kBoundary, kInput };

/// The kind of every node (kNone: no edge).
std::vector<NodeKind> node_kinds(const Dcel& d) {
  std::vector<NodeKind> kind(d.node_capacity(), NodeKind::kNone);
  for (std::uint32_t n = 0; n < d.node_capacity(); ++n)
    if (d.node(NodeId(n)).halfedge.valid()) kind[n] = NodeKind::kInterior;
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) {
    const HalfedgeId h(i);
    if (d.is_removed(h) || d.face_of(h) != kOuter) continue;
    // h runs along the outside of the boundary; prev(h) is the boundary edge before its origin.
    const HalfedgeId p = d.prev(h);
    const std::uint32_t a = d.boundary_tag(p), b = d.boundary_tag(h);
    bool corner = a != b;
    if (a == kNoTag && b == kNoTag) {
      const Point2 u = d.point(d.origin(p)), v = d.point(d.origin(h)), w = d.point(d.target(h));
      corner = (v.x - u.x) * (w.y - v.y) - (v.y - u.y) * (w.x - v.x) != 0.0;
    }
    NodeKind& k = kind[d.origin(h).idx()];
    if (corner)
      k = NodeKind::kInput;
    else if (k != NodeKind::kInput)
      k = NodeKind::kBoundary;
  }
  return kind;
}

/// Maps DCEL coordinates to the surface: (ox + (x − x0) s, oy + (y1 − y) s).
struct Frame {
  double x0 = 0, y1 = 0, scale = 1, ox = 0, oy = 0;
  double width = 1, height = 1;  // surface size
  [[nodiscard]] double X(double x) const { return ox + (x - x0) * scale; }
  [[nodiscard]] double Y(double y) const { return oy + (y1 - y) * scale; }
};

Frame frame(const Dcel& d, const std::vector<NodeKind>& kind, const PictureOptions& o) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::uint32_t n = 0; n < d.node_capacity(); ++n) {
    if (kind[n] == NodeKind::kNone) continue;
    const Point2 p = d.point(NodeId(n));
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  if (x0 > x1) x0 = y0 = x1 = y1 = 0.0;  // nothing to draw
  const double span = std::max(x1 - x0, y1 - y0);
  Frame f;
  f.scale = span > 0.0 ? o.size_px / span : 1.0;
  f.x0 = x0;
  f.y1 = y1;
  f.ox = o.margin_px;
  f.oy = o.margin_px + kBandHeight;
  f.width = std::max(std::ceil((x1 - x0) * f.scale + 2 * o.margin_px), 1.0);
  f.height = std::ceil((y1 - y0) * f.scale + 2 * o.margin_px + kBandHeight);
  return f;
}

void set(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

/// Adds the cycle starting at h to the current path.
void cycle_path(cairo_t* cr, const Dcel& d, const Frame& F, HalfedgeId start) {
  HalfedgeId h = start;
  bool first = true;
  do {
    const Point2 p = d.point(d.origin(h));
    if (first)
      cairo_move_to(cr, F.X(p.x), F.Y(p.y));
    else
      cairo_line_to(cr, F.X(p.x), F.Y(p.y));
    first = false;
    h = d.next(h);
  } while (h != start);
  cairo_close_path(cr);
}

/// Every live face filled by its size class (one fill, one SVG <path>, each; holes even-odd).
void fill_faces(cairo_t* cr, const Dcel& d, const Frame& F) {
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (std::uint32_t i = 0; i < d.face_capacity(); ++i) {
    const FaceId f(i);
    if (d.is_removed(f)) continue;
    const Face& face = d.face(f);
    cycle_path(cr, d, F, face.halfedge);
    for (const HalfedgeId h : d.inner_cycles(f)) cycle_path(cr, d, F, h);
    switch (face_size_class(d.face_size(f), d.inner_cycles(f).size())) {
      case FaceSizeClass::kQuad:
        set(cr, kQuadFill);
        break;
      case FaceSizeClass::kTemplate:
        set(cr, kTemplateFill);
        break;
      case FaceSizeClass::kLarger:
        set(cr, kLargerFill);
        break;
    }
    cairo_fill(cr);
  }
}

/// Interior edges thin in one stroke, then boundary edges thick in another.
void stroke_edges(cairo_t* cr, const Dcel& d, const Frame& F, const PictureOptions& o) {
  for (const bool boundary : {false, true}) {
    for (std::uint32_t i = 0; i < d.halfedge_capacity(); i += 2) {
      const HalfedgeId h(i);
      if (d.is_removed(h) || d.is_boundary(h) != boundary) continue;
      const Point2 a = d.point(d.origin(h)), b = d.point(d.target(h));
      cairo_move_to(cr, F.X(a.x), F.Y(a.y));
      cairo_line_to(cr, F.X(b.x), F.Y(b.y));
    }
    set(cr, boundary ? kBoundary : kEdge);
    cairo_set_line_width(cr, boundary ? o.boundary_width_px : o.edge_width_px);
    cairo_stroke(cr);
  }
}

/// Dot radii in pixels: small dots a fraction of the mean edge on the picture, within [1, 2.5].
struct Dots {
  double small = 2.0, input = 3.5;
};

Dots dot_radii(const Dcel& d, const Frame& F) {
  double sum = 0.0;
  std::uint64_t edges = 0;
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); i += 2) {
    const HalfedgeId h(i);
    if (d.is_removed(h)) continue;
    const Point2 a = d.point(d.origin(h)), b = d.point(d.target(h));
    sum += std::hypot(b.x - a.x, b.y - a.y) * F.scale;
    ++edges;
  }
  Dots r;
  if (edges > 0) r.small = std::clamp(0.12 * sum / double(edges), 1.0, 2.5);
  r.input = std::max(1.6 * r.small, 3.0);
  return r;
}

void dot(cairo_t* cr, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * M_PI);
}

/// Nodes by kind: interior orange, boundary sub-nodes small dark, input vertices large dark.
void draw_nodes(cairo_t* cr, const Dcel& d, const Frame& F, const std::vector<NodeKind>& kind,
                const Dots& r) {
  const NodeKind order[] = {NodeKind::kInterior, NodeKind::kBoundary, NodeKind::kInput};
  for (const NodeKind k : order) {
    for (std::uint32_t n = 0; n < d.node_capacity(); ++n) {
      if (kind[n] != k) continue;
      const Point2 p = d.point(NodeId(n));
      dot(cr, F.X(p.x), F.Y(p.y), k == NodeKind::kInput ? r.input : r.small);
    }
    set(cr, k == NodeKind::kInterior ? kInteriorNode : kBoundary);
    cairo_fill(cr);
  }
}

void font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

/// One legend entry: a swatch (square fill or dot) and its text.
struct LegendItem {
  Rgb colour;
  bool square;  // false: a dot
  double radius;
  std::string text;
};

/// The title line and, below it, the legend line, shrunk to fit the picture's width.
void draw_band(cairo_t* cr, const Frame& F, const PictureOptions& o, const std::string& title,
               const DcelPictureCounts& c, const Dots& r) {
  const double avail = std::max(F.width - 2 * o.margin_px, 1.0);
  std::string line = title.empty() ? "" : title + ": ";
  line += std::to_string(c.faces) + (c.faces == 1 ? " face, " : " faces, ") +
          std::to_string(c.nodes) + (c.nodes == 1 ? " node" : " nodes");
  cairo_text_extents_t ext;
  font(cr, 16.0, true);
  cairo_text_extents(cr, line.c_str(), &ext);
  if (ext.x_advance > avail) font(cr, 16.0 * avail / ext.x_advance, true);
  set(cr, kBoundary);
  cairo_move_to(cr, o.margin_px, o.margin_px + 16.0);
  cairo_show_text(cr, line.c_str());

  const std::vector<LegendItem> items = {
      {kQuadFill, true, 0, "4 nodes (" + std::to_string(c.quad_faces) + ")"},
      {kTemplateFill, true, 0, "6\u201310 nodes (" + std::to_string(c.template_faces) + ")"},
      {kLargerFill, true, 0, "larger (" + std::to_string(c.larger_faces) + ")"},
      {kBoundary, false, r.input, "input vertex (" + std::to_string(c.input_vertices) + ")"},
      {kBoundary, false, r.small, "boundary node (" + std::to_string(c.boundary_nodes) + ")"},
      {kInteriorNode, false, r.small, "interior node (" + std::to_string(c.interior_nodes) + ")"},
  };
  constexpr double kSwatch = 11.0, kGap = 5.0, kSpace = 16.0;
  font(cr, 12.0, false);
  double total = 0.0;
  for (const auto& it : items) {
    cairo_text_extents(cr, it.text.c_str(), &ext);
    total += kSwatch + kGap + ext.x_advance + kSpace;
  }
  const double s = std::min(1.0, avail / total);
  font(cr, 12.0 * s, false);
  const double base = o.margin_px + 38.0;
  double x = o.margin_px;
  for (const auto& it : items) {
    if (it.square) {
      cairo_rectangle(cr, x, base - kSwatch * s, kSwatch * s, kSwatch * s);
      set(cr, it.colour);
      cairo_fill_preserve(cr);
      set(cr, kEdge);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
    } else {
      dot(cr, x + kSwatch * s / 2, base - kSwatch * s / 2, std::max(it.radius, 2.0) * s);
      set(cr, it.colour);
      cairo_fill(cr);
    }
    x += (kSwatch + kGap) * s;
    set(cr, kBoundary);
    cairo_move_to(cr, x, base);
    cairo_show_text(cr, it.text.c_str());
    cairo_text_extents(cr, it.text.c_str(), &ext);
    x += ext.x_advance + kSpace * s;
  }
}

void draw(cairo_t* cr, const Dcel& d, const std::vector<NodeKind>& kind, const Frame& F,
          const PictureOptions& o, const std::string& title) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  fill_faces(cr, d, F);
  stroke_edges(cr, d, F, o);
  const Dots r = dot_radii(d, F);
  draw_nodes(cr, d, F, kind, r);
  draw_band(cr, F, o, title, dcel_picture_counts(d), r);
}

}  // namespace

FaceSizeClass face_size_class(std::uint32_t outer_nodes, std::size_t inner_cycles) {
  if (inner_cycles > 0 || outer_nodes > 10) return FaceSizeClass::kLarger;
  return outer_nodes == 4 ? FaceSizeClass::kQuad : FaceSizeClass::kTemplate;
}

DcelPictureCounts dcel_picture_counts(const Dcel& dcel) {
  DcelPictureCounts c;
  for (const NodeKind k : node_kinds(dcel)) {
    c.nodes += k != NodeKind::kNone;
    c.input_vertices += k == NodeKind::kInput;
    c.boundary_nodes += k == NodeKind::kBoundary;
    c.interior_nodes += k == NodeKind::kInterior;
  }
  for (std::uint32_t i = 0; i < dcel.face_capacity(); ++i) {
    const FaceId f(i);
    if (dcel.is_removed(f)) continue;
    ++c.faces;
    switch (face_size_class(dcel.face_size(f), dcel.inner_cycles(f).size())) {
      case FaceSizeClass::kQuad:
        ++c.quad_faces;
        break;
      case FaceSizeClass::kTemplate:
        ++c.template_faces;
        break;
      case FaceSizeClass::kLarger:
        ++c.larger_faces;
        break;
    }
  }
  return c;
}

void write_dcel_picture(std::ostream& out, PictureFormat format, const Dcel& dcel,
                        const std::string& title, const PictureOptions& options) {
  const std::vector<NodeKind> kind = node_kinds(dcel);
  const Frame F = frame(dcel, kind, options);
  render_picture(out, format, F.width, F.height,
                 [&](cairo_t* cr) { draw(cr, dcel, kind, F, options, title); });
}

void write_dcel_picture(const std::filesystem::path& path, const Dcel& dcel,
                        const std::string& title, const PictureOptions& options) {
  const PictureFormat format = picture_format(path);
  io::write_file_atomically(
      path, [&](std::ostream& out) { write_dcel_picture(out, format, dcel, title, options); });
}

}  // namespace quadra::mesh
