// Triangle .poly reader: sections, segment chaining into loops, outer/hole classification.
#include "geometry/triangle_poly_reader.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/number_parse.hpp"
#include "geometry/predicates.hpp"

namespace quadra::geometry {
namespace {

/// Non-empty, comment-stripped lines of the file, one at a time, with their numbers.
class Lines {
 public:
  Lines(std::istream& in, const std::string& source) : in_(in), source_(source) {}

  /// Tokens of the next non-empty line; throws at end of file saying what was expected.
  std::vector<std::string_view> next(const std::string& expected) {
    while (std::getline(in_, text_)) {
      ++number_;
      std::string_view view(text_);
      if (const auto hash = view.find('#'); hash != std::string_view::npos) {
        view = view.substr(0, hash);
      }
      auto tokens = split_coordinates(view);
      if (!tokens.empty()) return tokens;
    }
    throw InputError(source_ + ":" + std::to_string(number_) +
                     ": unexpected end of file, expected " + expected);
  }
  /// "FILE:LINE: " of the line last returned.
  std::string where() const { return source_ + ":" + std::to_string(number_) + ": "; }
  std::uint32_t number() const { return number_; }

 private:
  std::istream& in_;
  const std::string& source_;
  std::string text_;
  std::uint32_t number_ = 0;
};

/// Checks that a line has at least `count` tokens.
void need(const std::vector<std::string_view>& tokens, std::size_t count, const std::string& what,
          const Lines& lines) {
  if (tokens.size() < count) {
    throw InputError(lines.where() + "expected " + what + ", found " +
                     std::to_string(tokens.size()) + " value(s)");
  }
}

struct Segment {
  std::uint32_t a, b, line;
};

}  // namespace

RawPolygon read_triangle_poly(std::istream& in, const std::string& source) {
  Lines lines(in, source);

  auto header = lines.next("the vertex header '<#vertices> 2 <#attributes> <#markers>'");
  need(header, 2, "the vertex header '<#vertices> 2 <#attributes> <#markers>'", lines);
  const long long nverts = parse_count(header[0], lines.where());
  const long long dim = parse_count(header[1], lines.where());
  const long long nattr = header.size() > 2 ? parse_count(header[2], lines.where()) : 0;
  if (dim != 2) {
    throw InputError(lines.where() + "dimension is " + std::to_string(dim) + ", expected 2");
  }
  if (nverts == 0) {
    throw InputError(lines.where() +
                     "0 vertices: vertices in a separate .node file are not supported");
  }
  (void)nattr;  // attributes and markers are read past, not used
  std::vector<Point2> points;
  std::vector<std::uint32_t> vertex_line;
  long long base = 0;
  for (long long i = 0; i < nverts; ++i) {
    auto tok = lines.next("vertex " + std::to_string(i + 1) + " of " + std::to_string(nverts));
    need(tok, 3, "'<vertex id> <x> <y>'", lines);
    const long long id = parse_count(tok[0], lines.where());
    if (i == 0) {
      if (id > 1)
        throw InputError(lines.where() + "vertex ids must start at 0 or 1, found " +
                         std::to_string(id));
      base = id;
    } else if (id != base + i) {
      throw InputError(lines.where() + "vertex id " + std::to_string(id) +
                       " out of order, expected " + std::to_string(base + i));
    }
    points.push_back(
        Point2{parse_number(tok[1], lines.where()), parse_number(tok[2], lines.where())});
    vertex_line.push_back(lines.number());
  }

  auto seg_header = lines.next("the segment header '<#segments> <#markers>'");
  const long long nsegs = parse_count(seg_header[0], lines.where());
  if (nsegs == 0) {
    throw InputError(lines.where() + "no segments: Quadra needs the boundary given as segments");
  }
  std::vector<Segment> segments;
  std::vector<std::vector<std::uint32_t>> incident(points.size());
  for (long long i = 0; i < nsegs; ++i) {
    auto tok = lines.next("segment " + std::to_string(i + 1) + " of " + std::to_string(nsegs));
    need(tok, 3, "'<segment id> <endpoint> <endpoint>'", lines);
    std::uint32_t ends[2];
    for (int k = 0; k < 2; ++k) {
      const long long v = parse_count(tok[1 + k], lines.where());
      if (v < base || v >= base + nverts) {
        throw InputError(lines.where() + "segment endpoint " + std::to_string(v) +
                         " is not a vertex id (" + std::to_string(base) + ".." +
                         std::to_string(base + nverts - 1) + ")");
      }
      ends[k] = static_cast<std::uint32_t>(v - base);
    }
    if (ends[0] == ends[1]) {
      throw InputError(lines.where() + "segment joins vertex " + std::to_string(ends[0] + base) +
                       " to itself");
    }
    segments.push_back({ends[0], ends[1], lines.number()});
    incident[ends[0]].push_back(static_cast<std::uint32_t>(segments.size() - 1));
    incident[ends[1]].push_back(static_cast<std::uint32_t>(segments.size() - 1));
  }

  auto hole_header = lines.next("the hole header '<#holes>'");
  const long long nholes = parse_count(hole_header[0], lines.where());
  std::vector<Point2> hole_points;
  std::vector<std::uint32_t> hole_line;
  for (long long i = 0; i < nholes; ++i) {
    auto tok = lines.next("hole " + std::to_string(i + 1) + " of " + std::to_string(nholes));
    need(tok, 3, "'<hole id> <x> <y>'", lines);
    hole_points.push_back(
        Point2{parse_number(tok[1], lines.where()), parse_number(tok[2], lines.where())});
    hole_line.push_back(lines.number());
  }
  // The optional regional attributes section is not needed by Quadra.

  for (std::size_t v = 0; v < points.size(); ++v) {
    const std::size_t d = incident[v].size();
    if (d == 2) continue;
    const std::string where =
        source + ":" + std::to_string(vertex_line[v]) + ": vertex " + std::to_string(v + base);
    if (d == 0) {
      throw InputError(where + " is on no segment; Quadra meshes closed boundary loops only");
    }
    throw InputError(where + " is an endpoint of " + std::to_string(d) + " segment" +
                     (d == 1 ? "" : "s") +
                     "; each vertex must join exactly 2 (closed, simple loops)");
  }

  // Chain the segments into loops.
  std::vector<RawRing> loops;
  std::vector<bool> used(segments.size(), false);
  for (std::uint32_t s0 = 0; s0 < segments.size(); ++s0) {
    if (used[s0]) continue;
    RawRing ring;
    const std::uint32_t start = segments[s0].a;
    std::uint32_t cur = segments[s0].b, seg = s0;
    used[s0] = true;
    ring.points.push_back(points[start]);
    ring.lines.push_back(vertex_line[start]);
    while (cur != start) {
      ring.points.push_back(points[cur]);
      ring.lines.push_back(vertex_line[cur]);
      const auto& inc = incident[cur];
      seg = inc[0] == seg ? inc[1] : inc[0];
      used[seg] = true;
      cur = segments[seg].a == cur ? segments[seg].b : segments[seg].a;
    }
    loops.push_back(std::move(ring));
  }

  // Classify: the outer loop is inside no other loop; the others must hold a hole point.
  const std::size_t L = loops.size();
  std::vector<bool> nested(L, false);
  for (std::size_t i = 0; i < L; ++i) {
    for (std::size_t j = 0; j < L && !nested[i]; ++j) {
      nested[i] = j != i && point_in_ring(loops[j].points, loops[i].points[0]) != RingSide::outside;
    }
  }
  std::vector<std::size_t> tops;
  for (std::size_t i = 0; i < L; ++i) {
    if (!nested[i]) tops.push_back(i);
  }
  if (tops.size() != 1) {
    std::string msg = source + ": " + std::to_string(tops.size()) +
                      " boundary loops lie outside one another (loops through lines";
    for (std::size_t i : tops) {
      msg += ' ';
      msg += std::to_string(loops[i].lines[0]);
    }
    throw InputError(msg + "); Quadra meshes one polygon with one outer loop");
  }
  const std::size_t outer = tops[0];
  RawPolygon poly;
  poly.source = source;
  poly.rings.push_back(loops[outer]);
  std::vector<bool> hole_used(hole_points.size(), false);
  for (std::size_t i = 0; i < L; ++i) {
    if (i == outer) continue;
    bool has_hole = false;
    for (std::size_t h = 0; h < hole_points.size(); ++h) {
      if (point_in_ring(loops[i].points, hole_points[h]) == RingSide::inside) {
        has_hole = true;
        hole_used[h] = true;
      }
    }
    if (!has_hole) {
      throw InputError(source + ":" + std::to_string(loops[i].lines[0]) +
                       ": the boundary loop through this vertex lies inside the outer loop but "
                       "contains no hole point; internal boundaries are not supported");
    }
    poly.rings.push_back(loops[i]);
  }
  for (std::size_t h = 0; h < hole_points.size(); ++h) {
    if (!hole_used[h] && point_in_ring(loops[outer].points, hole_points[h]) == RingSide::inside) {
      throw InputError(source + ":" + std::to_string(hole_line[h]) +
                       ": this hole point lies inside the outer loop but in no hole loop");
    }
  }
  return poly;
}

}  // namespace quadra::geometry
