// The direct all-quad mesher, read as its story: subdivide, decompose, split, fill, smooth.
#include "mesh/quad_mesher.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/precision.hpp"
#include "geometry/validate.hpp"
#include "mesh/boundary_layers.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/chord.hpp"
#include "mesh/convex_decomposition.hpp"
#include "mesh/deadline.hpp"
#include "mesh/edge_rotation.hpp"
#include "mesh/face_fill.hpp"
#include "mesh/loop_pool.hpp"
#include "mesh/narrow_gaps.hpp"
#include "mesh/smoothing.hpp"
#include "mesh/split_faces.hpp"
#include "mesh/to_quad_mesh.hpp"

namespace quadra::mesh {

namespace {

/// Runs fn and records its wall time under name; the time limit is checked before and after.
template <class Fn>
void timed(StageTimes* times, const StageCallback& on_stage, const char* name, Fn&& fn) {
  check_deadline(name);
  if (on_stage) on_stage(name);
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  check_deadline(name);
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  if (times) times->stages.emplace_back(name, dt.count());
}

/// timed, then shows the DCEL the stage left to observer (outside the stage's time).
template <class Fn>
void stage(StageTimes* times, const StageCallback& on_stage, const StageObserver& observer,
           const Dcel& dcel, const char* name, Fn&& fn) {
  timed(times, on_stage, name, std::forward<Fn>(fn));
  if (observer) observer(name, dcel);
}

/// Smallest size a, in ulps of the largest coordinate, that check_size accepts.
constexpr double kMinUlpsPerSize = 1024.0;

/// Least height of the quads at a sharp corner, in ulps of its coordinates (check_sharp_corners).
constexpr double kMinUlpsAtCorner = 8.0;

/// Refuses a size at which the quads in a sharp convex corner would be only a few doubles high:
/// the tip quad spans about min(a, incident edges) along the corner, so its height is that
/// times sin θ / 2. Below kMinUlpsAtCorner ulps no strictly convex quad is representable there.
/// Likewise for a reflex corner over 270° (a slit of angle φ = 360° − θ) whose width
/// min(a, incident edges) · sin φ is below kMinUlpsAtCorner ulps: no chord direction that
/// leaves both of its angles under 180° is representable there (a mesh fuzzer finding).
void check_sharp_corners(const geometry::Polygon& polygon, double a) {
  auto ring = [&](const geometry::Ring& r, std::size_t index) {
    const std::size_t n = r.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto &p = r.points[(i + n - 1) % n], &v = r.points[i], &q = r.points[(i + 1) % n];
      const double ux = p.x - v.x, uy = p.y - v.y, wx = q.x - v.x, wy = q.y - v.y;
      const double lu = std::hypot(ux, uy), lw = std::hypot(wx, wy);
      const double sine = (uy * wx - ux * wy) / (lu * lw);       // > 0: a left (convex) turn
      if (!(sine != 0.0) || ux * wx + uy * wy <= 0.0) continue;  // edges less than 90° apart
      const double ulp = geometry::ulp(std::max(std::abs(v.x), std::abs(v.y)));
      // A convex corner holds the tip quad, about half as high as the corner is wide; a reflex
      // one (a slit, over 270°) needs a chord within its 360° − θ of the bisector, which the
      // slit's width one element from its end must resolve.
      const bool convex = sine > 0.0;
      const double extent = std::min({a, lu, lw}) * std::abs(sine) / (convex ? 2.0 : 1.0);
      const double least = convex ? kMinUlpsAtCorner : kMinUlpsAtSlit;
      if (extent >= least * ulp) continue;
      const double degrees = std::asin(std::min(1.0, std::abs(sine))) * 180.0 / std::numbers::pi;
      std::ostringstream msg;
      msg.precision(17);
      msg << geometry::ring_label(index) << " vertex " << r.source_vertex[i] << " at (" << v.x
          << ", " << v.y << "): its ";
      msg.precision(3);
      if (convex)
        msg << "corner of " << degrees
            << " degrees is too sharp for the precision of the coordinates at a = " << a
            << ": the quads in it would be " << extent / ulp << " ulps (" << ulp << ") high";
      else
        msg << "reflex corner, a slit of " << degrees
            << " degrees, is too narrow for the precision of the coordinates at a = " << a
            << ": the slit would be " << extent / ulp << " ulps (" << ulp
            << ") wide one element from its end";
      msg << ", below " << least << "; use a larger size or move the polygon nearer the origin";
      throw geometry::InputError(msg.str());
    }
  };
  ring(polygon.outer, 0);
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) ring(polygon.holes[h], h + 1);
}

/// Refuses sizes that cannot give a sensible mesh, before any allocation.
void check_size(const geometry::Polygon& polygon, const MeshOptions& options) {
  const double a = options.size;
  if (!std::isfinite(a) || a <= 0.0) {
    std::ostringstream msg;
    msg << "element size a = " << a << " must be a positive finite number";
    throw geometry::InputError(msg.str());
  }
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& p : polygon.outer.points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  if (a > std::max(xmax - xmin, ymax - ymin)) {
    std::ostringstream msg;
    msg << "element size a = " << a << " is larger than the polygon (bounding box " << xmax - xmin
        << " x " << ymax - ymin << ")";
    throw geometry::InputError(msg.str());
  }
  // Sub-nodes a apart must be distinct doubles, and quads of size a must be representable well
  // enough to be checked and smoothed: a must span at least kMinUlpsPerSize ulps of the largest
  // coordinate (a polygon far from the origin has coarse coordinates).
  double largest = 0.0;
  auto widen = [&](const geometry::Ring& r) {
    for (const auto& p : r.points) largest = std::max({largest, std::abs(p.x), std::abs(p.y)});
  };
  widen(polygon.outer);
  for (const auto& h : polygon.holes) widen(h);
  const double ulp = geometry::ulp(largest);
  if (a < kMinUlpsPerSize * ulp) {
    std::ostringstream msg;
    msg << "element size a = " << a
        << " is below the precision of the coordinates: at |x| or |y| = " << largest
        << " doubles are " << ulp << " apart, and a must be at least " << kMinUlpsPerSize
        << " times that (" << kMinUlpsPerSize * ulp
        << "); use a larger size or move the polygon nearer the origin";
    throw geometry::InputError(msg.str());
  }
  check_sharp_corners(polygon, a);
  check_narrow_gaps(polygon, a);
  const double estimate = estimate_quads(polygon, a);
  if (estimate > double(options.max_elements)) {
    std::ostringstream msg;
    msg << "element size a = " << a << " would give about " << std::llround(estimate)
        << " quads, above the limit of " << options.max_elements
        << " (raise --max-elements or use a larger size)";
    throw geometry::InputError(msg.str());
  }
  const double bytes = estimate_mesh_bytes(polygon, a);
  const std::uint64_t available = options.max_memory ? 0 : available_memory_bytes();
  const double limit = options.max_memory ? double(options.max_memory) : double(available);
  if (limit > 0.0 && bytes > limit) {
    constexpr double kMB = 1024.0 * 1024.0;
    std::ostringstream msg;
    msg << "element size a = " << a << " would need about " << std::llround(bytes / kMB)
        << " MB, above ";
    if (options.max_memory)
      msg << "the limit of " << std::llround(limit / kMB) << " MB (raise --max-memory";
    else
      msg << "the " << std::llround(limit / kMB) << " MB of memory available (free memory";
    msg << " or use a larger size)";
    throw geometry::InputError(msg.str());
  }
}

/// Faces planned at once by the second pass of fill_all_faces: enough to share among threads,
/// few enough that its grids (about the size of their quads) add little to the peak memory, and
/// a deadline is checked between batches.
constexpr std::uint32_t kFillBatch = 256;

/// Faces planned at once by the first pass (whose plans are small: the grids are only counted),
/// in claims of kFillChunk faces: the pass waits for its slowest claim at the end of every batch,
/// and a template search can take a hundred times a small face's plan. At 1e6 quads on norway,
/// two threads (46 240 faces): the pass took 0.327 s against 0.390 s with batches of 256 faces
/// in claims of 64 (least of six alternating runs; the same plans).
constexpr std::uint32_t kFillPlanBatch = 2048, kFillChunk = 8;

/// Fills every face left by the splitters with quads, in two passes (plan_face_fill reads the
/// dcel only, so both run on `threads` threads):
///  1. every face is planned except the structured patches' grids (nearly all the quads), which
///     are only counted; the dcel then grows once, to the exact size (doubling arrays would
///     hold up to twice the records, and a copy of the old ones while growing: peak memory);
///  2. batch by batch, the grids are planned from the faces' rings (plan_deferred_grid), then
///     every plan is inserted in face order.
/// A plan adds interior nodes only, so the others stay valid, and the mesh is the one
/// face-by-face filling gives, for any thread count. An error is raised at its face, in order.
void fill_all_faces(Dcel& dcel, int threads) {
  const std::uint32_t faces = dcel.face_capacity();  // new faces are quads already
  const auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  std::optional<LoopPool> pool;
  if (const int n = resolve_threads(threads); n > 1 && faces > kFillBatch) pool.emplace(n);
  std::vector<FaceFill> fills(faces);
  std::vector<std::exception_ptr> errors(faces);
  // Plans fills[k] for k in [begin, begin + count), the structured patches' grids deferred.
  auto plan_range = [&](std::uint32_t begin, std::uint32_t count) {
    const LoopPool::Body plan = [&](std::size_t lo, std::size_t hi, std::size_t) {
      for (std::size_t k = begin + lo; k < begin + hi; ++k) {
        const FaceId f{std::uint32_t(k)};
        if (dcel.is_removed(f) || errors[k]) continue;
        try {
          fills[k] = plan_face_fill(dcel, f, line, true);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    if (pool)
      pool->run(count, kFillChunk, plan);
    else
      plan(0, count, 0);
  };
  for (std::uint32_t begin = 0; begin < faces; begin += kFillPlanBatch) {
    check_deadline("fill_faces");  // --time-limit: a huge face's plan alone can take seconds
    plan_range(begin, std::min(kFillPlanBatch, faces - begin));
  }
  FillGrowth total;
  for (const FaceFill& fill : fills) {
    const FillGrowth g = fill_growth(fill);
    total.nodes += g.nodes, total.halfedges += g.halfedges, total.faces += g.faces;
  }
  dcel.reserve_more(total.nodes, total.halfedges, total.faces);
  for (std::uint32_t begin = 0; begin < faces; begin += kFillBatch) {
    check_deadline("fill_faces");
    const std::uint32_t count = std::min(kFillBatch, faces - begin);
    // The deferred grids, from the rings alone (the first pass checked these faces already).
    const LoopPool::Body grids = [&](std::size_t lo, std::size_t hi, std::size_t) {
      for (std::size_t k = begin + lo; k < begin + hi; ++k) {
        const FaceId f{std::uint32_t(k)};
        if (dcel.is_removed(f) || errors[k] || fills[k].kind != FaceFill::Kind::kDeferred) continue;
        try {
          fills[k] = plan_deferred_grid(f, face_points(dcel, f));
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    if (pool)
      pool->run(count, 4, grids);
    else
      grids(0, count, 0);
    for (std::uint32_t k = begin; k < begin + count; ++k) {
      if (errors[k]) std::rethrow_exception(errors[k]);
      if (!dcel.is_removed(FaceId(k))) apply_face_fill(dcel, FaceId(k), fills[k]);
      fills[k] = FaceFill{};  // its plan's memory goes back as the dcel fills
    }
  }
}

}  // namespace

double StageTimes::total() const {
  double s = 0.0;
  for (const auto& [name, t] : stages) s += t;
  return s;
}

double estimate_quads(const geometry::Polygon& polygon, double a) {
  return geometry::signed_area(polygon) / (a * a);  // holes are clockwise: negative
}

double estimate_mesh_bytes(const geometry::Polygon& polygon, double a) {
  // Boundary-heavy inputs (many vertices, long coastlines) give more quads than area / a²: each
  // boundary segment brings about one quad more.
  double segments = 0.0;
  auto ring = [&](const geometry::Ring& r) {
    const std::size_t n = r.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = r.points[i];
      const auto& q = r.points[(i + 1) % n];
      segments += std::ceil(std::hypot(q.x - p.x, q.y - p.y) / a);
    }
  };
  ring(polygon.outer);
  for (const auto& h : polygon.holes) ring(h);
  return kBytesPerQuad * (estimate_quads(polygon, a) + segments);
}

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

namespace {

/// The time limit must be a finite number >= 0, the thread count >= 0.
void check_time_limit(const MeshOptions& options) {
  if (!(options.time_limit >= 0.0) || !std::isfinite(options.time_limit)) {
    std::ostringstream msg;
    msg << "time limit " << options.time_limit << " s must be a finite number >= 0 (0: none)";
    throw geometry::InputError(msg.str());
  }
  if (options.threads < 0)
    throw geometry::InputError("threads " + std::to_string(options.threads) +
                               " must be >= 0 (0: all cores)");
}

/// A mesh whose shortest edge is below this share of its bounding box's diagonal has nodes a
/// rounding apart (meshcheck reads them as one place: its tolerance is 2e-9 of the diagonal).
constexpr double kMinEdgeShare = 1e-8;

/// Whether every edge of every face is at least kMinEdgeShare of the diagonal long.
bool edges_resolvable(const Dcel& dcel) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (std::uint32_t n = 0; n < dcel.node_capacity(); ++n) {
    const Point2 p = dcel.point(NodeId{n});
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  const double least = kMinEdgeShare * std::hypot(xmax - xmin, ymax - ymin);
  for (std::uint32_t h = 0; h < dcel.halfedge_capacity(); h += 2) {
    const HalfedgeId he{h};
    if (dcel.is_removed(he)) continue;
    const Point2 a = dcel.point(dcel.origin(he)), b = dcel.point(dcel.target(he));
    if (std::hypot(b.x - a.x, b.y - a.y) < least) return false;
  }
  return true;
}

/// One run of the pipeline; `layered` says whether the boundary layers built any layer.
Dcel build_dcel_once(const geometry::Polygon& polygon, const MeshOptions& options,
                     StageTimes* times, const StageCallback& on_stage,
                     const StageObserver& observer, bool& layered) {
  check_size(polygon, options);
  Dcel dcel;
  stage(times, on_stage, observer, dcel, "subdivide_boundary",
        [&] { dcel = make_boundary_dcel(polygon, plan_boundary(polygon, options.size)); });
  layered = false;
  if (options.layers)
    stage(times, on_stage, observer, dcel, "add_boundary_layers",
          [&] { layered = add_boundary_layers(dcel, options.size).rings > 0; });
  stage(times, on_stage, observer, dcel, "decompose_convex",
        [&] { decompose_convex(dcel, options); });
  stage(times, on_stage, observer, dcel, "split_faces", [&] { split_faces(dcel, options); });
  stage(times, on_stage, observer, dcel, "fill_faces",
        [&] { fill_all_faces(dcel, options.threads); });
  if (options.rotate)
    stage(times, on_stage, observer, dcel, "rotate_edges", [&] { (void)rotate_edges(dcel); });
  if (options.smooth)
    stage(times, on_stage, observer, dcel, "smooth",
          [&] { smooth(dcel, options.smoothing_iterations, options.threads); });
  return dcel;
}

/// The pipeline up to the finished DCEL, under the caller's deadline. Where the boundary layers
/// left a place that the later stages could fill only with nodes a rounding apart (a campaign's
/// thin hole in a dense ellipse: two nodes 4e-10 apart), the polygon is meshed again without
/// them (the discarded run's time is reported as "discarded_layered_run").
Dcel build_dcel(const geometry::Polygon& polygon, const MeshOptions& options, StageTimes* times,
                const StageCallback& on_stage, const StageObserver& observer) {
  bool layered = false;
  Dcel dcel = build_dcel_once(polygon, options, times, on_stage, observer, layered);
  if (!layered || edges_resolvable(dcel)) return dcel;
  MeshOptions plain = options;
  plain.layers = false;
  const double discarded = times ? times->total() : 0.0;
  if (times) times->stages.clear();
  Dcel again = build_dcel_once(polygon, plain, times, on_stage, observer, layered);
  if (times) times->stages.emplace_back("discarded_layered_run", discarded);
  return again;
}

}  // namespace

Dcel mesh_polygon_dcel(const geometry::Polygon& polygon, const MeshOptions& options,
                       StageTimes* times, const StageCallback& on_stage,
                       const StageObserver& observer) {
  check_time_limit(options);
  const ScopedDeadline deadline(options.time_limit);
  return build_dcel(polygon, options, times, on_stage, observer);
}

MeshResult mesh_polygon(const geometry::Polygon& polygon, const MeshOptions& options,
                        const StageCallback& on_stage, const StageObserver& observer) {
  check_time_limit(options);
  const ScopedDeadline deadline(options.time_limit);
  MeshResult result;
  Dcel dcel = build_dcel(polygon, options, &result.times, on_stage, observer);
  timed(&result.times, on_stage, "export", [&] { result.mesh = to_quad_mesh(dcel); });
  return result;
}

}  // namespace quadra::mesh
