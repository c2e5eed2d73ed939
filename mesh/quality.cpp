// Quad quality: Verdict definitions, computed exactly as tests/tools/meshcheck.py does.
#include "mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace quadra::mesh {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// numpy's float modulo (npy_divmod): the result has the sign of the divisor, so a tiny
// negative angle becomes 360.0 exactly, as in meshcheck.
double py_mod(double a, double b) {
  double m = std::fmod(a, b);
  if (m != 0.0) {
    if ((b < 0) != (m < 0)) m += b;
  } else {
    m = std::copysign(0.0, b);
  }
  return m;
}

double degrees(double rad) { return rad * (180.0 / std::numbers::pi); }

std::vector<double> edges_range(double lo, double hi, int bins) {
  std::vector<double> e(bins + 1);
  for (int i = 0; i <= bins; ++i) e[i] = lo + (hi - lo) * (double(i) / bins);
  e.back() = hi;
  return e;
}

}  // namespace

QuadQuality quad_quality(const std::array<geometry::Point2, 4>& p) {
  QuadQuality q;
  double sj = kInf, amin = kInf, amax = -kInf, lmin = kInf, lmax = -kInf, dev = -kInf;
  bool nan_len = false;
  double area2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    const geometry::Point2& c = p[i];
    const geometry::Point2& n = p[(i + 1) % 4];
    const geometry::Point2& v = p[(i + 3) % 4];
    const double e1x = n.x - c.x, e1y = n.y - c.y;
    const double e2x = v.x - c.x, e2y = v.y - c.y;
    const double cr = e1x * e2y - e1y * e2x;
    const double dt = e1x * e2x + e1y * e2y;
    const double l1 = std::sqrt(e1x * e1x + e1y * e1y);
    const double l2 = std::sqrt(e2x * e2x + e2y * e2y);
    double s = cr / (l1 * l2);
    if (std::isnan(s)) s = -1.0;  // numpy.nan_to_num(..., nan=-1)
    sj = std::min(sj, s);
    const double ang = py_mod(degrees(std::atan2(cr, dt)), 360.0);
    amin = std::min(amin, ang);
    amax = std::max(amax, ang);
    dev = std::max(dev, std::abs(90.0 - ang));
    if (std::isnan(l1)) nan_len = true;
    lmin = std::min(lmin, l1);
    lmax = std::max(lmax, l1);
    area2 += c.x * n.y - n.x * c.y;
  }
  q.scaled_jacobian = sj;
  q.min_angle = amin;
  q.max_angle = amax;
  q.eta = 1.0 - dev / 90.0;
  double er = lmax / lmin;
  if (std::isnan(er) || nan_len) er = kInf;  // numpy.nan_to_num(..., nan=inf)
  q.edge_ratio = er;
  q.area = 0.5 * area2;
  return q;
}

namespace {

double signed_area(const QuadMesh& mesh, const std::array<std::uint32_t, 4>& quad) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& c = mesh.nodes.at(quad[i]);
    const auto& n = mesh.nodes.at(quad[(i + 1) % 4]);
    s += c.x * n.y - n.x * c.y;
  }
  return 0.5 * s;
}

bool mesh_is_ccw(const QuadMesh& mesh) {
  double total = 0.0;
  for (const auto& quad : mesh.quads) total += signed_area(mesh, quad);
  return total >= 0.0;
}

}  // namespace

std::vector<QuadQuality> quad_qualities(const QuadMesh& mesh) {
  const bool ccw = mesh_is_ccw(mesh);
  std::vector<QuadQuality> out;
  out.reserve(mesh.quads.size());
  for (const auto& quad : mesh.quads) {
    std::array<geometry::Point2, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = mesh.nodes.at(quad[ccw ? i : 3 - i]);
    out.push_back(quad_quality(c));  // area > 0 when the quad agrees with the orientation
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  const double quantile = q / 100.0;
  const double n = double(v.size());
  const double virt = (n - 1.0) * quantile;
  std::size_t lo = 0, hi = 0;
  if (virt >= n - 1.0) {
    lo = hi = v.size() - 1;
  } else if (virt < 0.0) {
    lo = hi = 0;
  } else {
    lo = std::size_t(std::floor(virt));
    hi = lo + 1;
  }
  // Only the order statistics lo and hi are needed: O(n) selection, not a sort (NaNs, if any,
  // would make both orders unspecified alike).
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(lo), v.end());
  const double a = v[lo];
  if (hi != lo)
    std::nth_element(v.begin() + std::ptrdiff_t(lo) + 1, v.begin() + std::ptrdiff_t(hi), v.end());
  const double b = v[hi];
  const double gamma = virt - std::floor(virt);
  const double diff = b - a;
  // numpy's _lerp: a + diff·t, or b - diff·(1 - t) when t >= 0.5.
  return gamma >= 0.5 ? b - diff * (1.0 - gamma) : a + diff * gamma;
}

Histogram make_histogram(const std::vector<double>& values, std::vector<double> edges) {
  if (edges.size() < 2) throw std::invalid_argument("make_histogram: need at least 2 bin edges");
  Histogram h;
  h.counts.assign(edges.size() - 1, 0);
  for (double x : values) {
    if (!(x >= edges.front())) {
      ++h.below;
    } else if (x > edges.back()) {
      ++h.above;
    } else {
      auto it = std::upper_bound(edges.begin(), edges.end(), x);
      std::size_t bin = std::size_t(it - edges.begin());
      bin = bin == 0 ? 0 : bin - 1;
      if (bin >= h.counts.size()) bin = h.counts.size() - 1;  // x == last edge
      ++h.counts[bin];
    }
  }
  h.edges = std::move(edges);
  return h;
}

MetricSummary summarize(const std::vector<double>& values, std::vector<double> histogram_edges) {
  MetricSummary s;
  s.count = values.size();
  if (values.empty()) {
    s.min = s.mean = s.p01 = s.max = kNaN;
  } else {
    s.min = *std::min_element(values.begin(), values.end());
    s.max = *std::max_element(values.begin(), values.end());
    double sum = 0.0;
    for (double x : values) sum += x;
    s.mean = sum / double(values.size());
    s.p01 = percentile(values, 1.0);
  }
  s.histogram = make_histogram(values, std::move(histogram_edges));
  return s;
}

NodeTopology node_topology(std::size_t n, std::span<const std::array<std::uint32_t, 4>> quads,
                           std::span<const std::array<std::uint32_t, 3>> triangles) {
  // Unique edges (a, b) as keys a·n + b with a < b; boundary = edges used once.
  std::vector<std::uint64_t> keys;
  keys.reserve(4 * quads.size() + 3 * triangles.size());
  const auto add = [&](std::uint64_t a, std::uint64_t b) {
    keys.push_back(std::min(a, b) * n + std::max(a, b));
  };
  for (const auto& q : quads)
    for (int i = 0; i < 4; ++i) add(q[i], q[(i + 1) % 4]);
  for (const auto& t : triangles)
    for (int i = 0; i < 3; ++i) add(t[i], t[(i + 1) % 3]);
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> valence(n, 0);
  std::vector<char> used(n, 0), boundary(n, 0);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    const std::size_t a = keys[i] / n, b = keys[i] % n;
    ++valence[a];
    ++valence[b];
    used[a] = used[b] = 1;
    if (j - i == 1) boundary[a] = boundary[b] = 1;
    i = j;
  }
  NodeTopology t;
  for (std::size_t v = 0; v < n; ++v) {
    if (!used[v] || boundary[v]) continue;
    ++t.interior_nodes;
    ++t.valence_histogram[valence[v]];
    if (valence[v] != 4) ++t.irregular_nodes;
  }
  t.irregular_fraction =
      t.interior_nodes ? double(t.irregular_nodes) / double(t.interior_nodes) : 0.0;
  return t;
}

QualityReport mesh_quality(const QuadMesh& mesh) {
  QualityReport r;
  const std::size_t n = mesh.nodes.size();
  r.nodes = n;
  r.quads = mesh.quads.size();
  for (const auto& quad : mesh.quads)
    for (std::uint32_t v : quad)
      if (v >= n)
        throw std::out_of_range("mesh_quality: a quad refers to node " + std::to_string(v) +
                                " of " + std::to_string(n));

  const std::vector<QuadQuality> qs = quad_qualities(mesh);
  std::vector<double> sj, amin, amax, er, eta, area;
  for (auto* v : {&sj, &amin, &amax, &er, &eta, &area}) v->reserve(qs.size());
  std::size_t in_range = 0;
  for (const QuadQuality& q : qs) {
    sj.push_back(q.scaled_jacobian);
    amin.push_back(q.min_angle);
    amax.push_back(q.max_angle);
    er.push_back(q.edge_ratio);
    eta.push_back(q.eta);
    area.push_back(q.area);
    if (q.area <= 0.0) ++r.inverted;
    if (q.min_angle >= 45.0 && q.max_angle <= 135.0) ++in_range;
    if (q.scaled_jacobian < 0.3) ++r.sj_below_0_3;
  }
  // meshcheck's "nonconvex": the smallest corner cross product is <= 0. Same sign as the
  // scaled Jacobian except at a zero-length edge (cross 0, scaled Jacobian -1): both count.
  for (const QuadQuality& q : qs)
    if (q.scaled_jacobian <= 0.0) ++r.invalid;
  r.angles_in_45_135 = qs.empty() ? kNaN : double(in_range) / double(qs.size());

  r.scaled_jacobian = summarize(sj, edges_range(-1.0, 1.0, 20));
  r.min_angle = summarize(amin, edges_range(0.0, 180.0, 18));
  r.max_angle = summarize(amax, edges_range(0.0, 360.0, 36));
  r.edge_ratio = summarize(er, {1.0, 1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0, 100.0});
  r.eta = summarize(eta, edges_range(0.0, 1.0, 10));
  {
    double sum = 0.0;
    for (double a : area) sum += a;
    const double mean = area.empty() ? 0.0 : std::abs(sum / double(area.size()));
    std::vector<double> rel = {0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 4.0, kInf};
    if (mean > 0.0)
      for (double& e : rel) e *= mean;
    else
      rel = {0.0, kInf};
    r.area = summarize(area, rel);
  }

  // Topology, as meshcheck: unique edges, boundary = edges used once, valence = unique edges.
  NodeTopology topology = node_topology(n, mesh.quads, {});
  r.interior_nodes = topology.interior_nodes;
  r.irregular_nodes = topology.irregular_nodes;
  r.irregular_fraction = topology.irregular_fraction;
  r.valence_histogram = std::move(topology.valence_histogram);
  return r;
}

}  // namespace quadra::mesh
