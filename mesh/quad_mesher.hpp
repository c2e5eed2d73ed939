#pragma once
// The direct all-quad mesher: the whole pipeline of DESIGN §1 on one polygon.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/polygon.hpp"
#include "mesh/dcel.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// Wall time of each stage, in seconds, in pipeline order.
struct StageTimes {
  std::vector<std::pair<std::string, double>> stages;  ///< (stage name, seconds)
  /// Sum of all stages.
  [[nodiscard]] double total() const;
};

/// What mesh_polygon returns: the finished mesh and how long each stage took.
struct MeshResult {
  QuadMesh mesh;     ///< all quads, CCW, boundary tagged by input edge
  StageTimes times;  ///< per-stage seconds
};

/// Called when a stage starts (stage name), e.g. to show progress on a terminal.
using StageCallback = std::function<void(const std::string&)>;

/// Called after each stage that ran, with its name ("subdivide_boundary", "decompose_convex",
/// "split_faces", "fill_faces", "rotate_edges", "smooth"; no "rotate_edges" or "smooth" with
/// options.rotate or options.smooth false) and the DCEL as
/// that stage left it (removed records still in place), e.g. to draw it. Not timed as part of
/// the stage; an exception it throws propagates out of the mesher.
using StageObserver = std::function<void(const char* stage, const Dcel& dcel)>;

/// Expected number of quads for size a: about area / a² (used to refuse oversized requests).
/// Inputs: validated polygon, a > 0 (polygon units). Output: estimate (may exceed 2^53).
double estimate_quads(const geometry::Polygon& polygon, double a);

/// Bytes a mesh of size a takes at its peak (DCEL, smoothing arrays, export): ~300 B per quad
/// (measured: the square at 1e6 quads peaks at 271 MB), counting estimate_quads plus one quad
/// per boundary segment of length a. Inputs: validated polygon, a > 0.
double estimate_mesh_bytes(const geometry::Polygon& polygon, double a);

/// Bytes per quad assumed by estimate_mesh_bytes.
inline constexpr double kBytesPerQuad = 300.0;

/// MemAvailable of /proc/meminfo in bytes, 0 if unknown.
std::uint64_t available_memory_bytes();

/// Meshes a validated polygon with element size options.size: subdivide_boundary,
/// decompose_convex, split_faces, fill_face on every face, smooth. Throws geometry::InputError
/// for an unusable size (NaN, <= 0, larger than the polygon, an estimate above
/// options.max_elements, a memory estimate above options.max_memory or the available memory),
/// an unusable options.time_limit (NaN, < 0) or when the time limit is exceeded ("time limit of
/// S s exceeded in stage X"), and std::logic_error if a stage breaks its contract (a bug).
/// observer, if set, sees the DCEL after each stage (StageObserver); empty costs nothing.
MeshResult mesh_polygon(const geometry::Polygon& polygon, const MeshOptions& options,
                        const StageCallback& on_stage = {}, const StageObserver& observer = {});

/// The same pipeline, stopping before export: the finished DCEL (for tests and tools).
Dcel mesh_polygon_dcel(const geometry::Polygon& polygon, const MeshOptions& options,
                       StageTimes* times = nullptr, const StageCallback& on_stage = {},
                       const StageObserver& observer = {});

}  // namespace quadra::mesh
