#pragma once
// Parameters of the direct quad mesher (DESIGN §4–§7).
#include <cstdint>

namespace quadra::mesh {

/// Weights of the splitting cost c1·φ + c2·ℓ + c3·σ + c4·β (DESIGN §5): φ angle, ℓ length/a,
/// σ segment-count misfit, β area balance. Defaults are documented in docs/algorithms.md.
struct CostWeights {
  double angle = 1.0;    ///< c1: weight of the angle term φ ∈ [0, 1]
  double length = 0.25;  ///< c2: weight of the length term ℓ = chord length / a
  double factor = 0.5;   ///< c3: weight of σ = |len/a − m| (m the parity-correct count)
  double balance = 0.5;  ///< c4: weight of β = |A1 − A2| / (A1 + A2)
};

/// Everything the mesher needs besides the polygon.
struct MeshOptions {
  double size = 0.0;    ///< target element size a (polygon units), > 0
  CostWeights weights;  ///< splitting cost weights
  bool layers = true;   ///< graded layers along densely subdivided rings (mesh/boundary_layers.hpp)
  bool rotate = true;   ///< rotate edges where that evens node valences (mesh/edge_rotation.hpp)
  bool smooth = true;   ///< run validity-guarded smoothing (DESIGN §7)
  int smoothing_iterations = 60;  ///< most sweeps of smoothing (it stops when no node is due)
  /// threads of split and fill planning and of smoothing, >= 0 (0: hardware_concurrency); the
  /// same mesh for any
  int threads = 0;
  std::uint64_t max_elements = 20'000'000;  ///< refuse up front when the estimate exceeds this
  /// Refuse up front when the memory estimate (estimate_mesh_bytes) exceeds this many bytes;
  /// 0: the machine's available memory (MemAvailable of /proc/meminfo).
  std::uint64_t max_memory = 0;
  double time_limit = 0.0;  ///< seconds of meshing allowed (0: no limit); checked in the stages
};

}  // namespace quadra::mesh
