// The direct all-quad mesher, read as its story: subdivide, decompose, split, fill, smooth.
#include "mesh/quad_mesher.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/input_error.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/convex_decomposition.hpp"
#include "mesh/face_fill.hpp"
#include "mesh/smoothing.hpp"
#include "mesh/split_faces.hpp"
#include "mesh/to_quad_mesh.hpp"

namespace quadra::mesh {

namespace {

double ring_area(const geometry::Ring& r) {
  double s = 0.0;
  const std::size_t n = r.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = r.points[i];
    const auto& b = r.points[(i + 1) % n];
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}

/// Runs fn and records its wall time under name.
template <class Fn>
void timed(StageTimes* times, const StageCallback& on_stage, const char* name, Fn&& fn) {
  if (on_stage) on_stage(name);
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  if (times) times->stages.emplace_back(name, dt.count());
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
  const double estimate = estimate_quads(polygon, a);
  if (estimate > double(options.max_elements)) {
    std::ostringstream msg;
    msg << "element size a = " << a << " would give about " << std::llround(estimate)
        << " quads, above the limit of " << options.max_elements
        << " (raise --max-elements or use a larger size)";
    throw geometry::InputError(msg.str());
  }
}

/// Fills every face left by the splitters with quads.
void fill_all_faces(Dcel& dcel, double a) {
  const std::uint32_t faces = dcel.face_capacity();  // new faces are quads already
  for (std::uint32_t k = 0; k < faces; ++k)
    if (!dcel.is_removed(FaceId(k))) fill_face(dcel, FaceId(k), a);
}

}  // namespace

double StageTimes::total() const {
  double s = 0.0;
  for (const auto& [name, t] : stages) s += t;
  return s;
}

double estimate_quads(const geometry::Polygon& polygon, double a) {
  double area = ring_area(polygon.outer);
  for (const auto& h : polygon.holes) area += ring_area(h);  // holes are clockwise: negative
  return area / (a * a);
}

Dcel mesh_polygon_dcel(const geometry::Polygon& polygon, const MeshOptions& options,
                       StageTimes* times, const StageCallback& on_stage) {
  check_size(polygon, options);
  Dcel dcel;
  timed(times, on_stage, "subdivide_boundary",
        [&] { dcel = make_boundary_dcel(polygon, plan_boundary(polygon, options.size)); });
  timed(times, on_stage, "decompose_convex", [&] { decompose_convex(dcel, options); });
  timed(times, on_stage, "split_faces", [&] { split_faces(dcel, options); });
  timed(times, on_stage, "fill_faces", [&] { fill_all_faces(dcel, options.size); });
  if (options.smooth)
    timed(times, on_stage, "smooth", [&] { smooth(dcel, options.smoothing_iterations); });
  return dcel;
}

MeshResult mesh_polygon(const geometry::Polygon& polygon, const MeshOptions& options,
                        const StageCallback& on_stage) {
  MeshResult result;
  Dcel dcel = mesh_polygon_dcel(polygon, options, &result.times, on_stage);
  timed(&result.times, on_stage, "export", [&] { result.mesh = to_quad_mesh(dcel); });
  return result;
}

}  // namespace quadra::mesh
