#pragma once
// Gmsh (its C++ API, libgmsh-dev) as a baseline for `quadra bench`: optional at build time
// (QUADRA_HAVE_GMSH); without it gmsh_available() is false and gmsh_mesh throws.
#include <string>

#include "geometry/polygon.hpp"
#include "mesh/mixed_mesh.hpp"

namespace quadra::apps {

/// Gmsh settings: the two of the anchor figures (/work/shared/data/polygons/gmsh-anchor.csv)
/// and the same two on Gmsh's Frontal-Delaunay (6), which is faster on most inputs.
enum class GmshSetting {
  blossom,       ///< Mesh.Algorithm 8 (Frontal-Delaunay for quads; CrossFieldClosestPoint 0),
                 ///< RecombineAll, RecombinationAlgorithm 1 (Blossom)
  allquad,       ///< the same + Mesh.SubdivisionAlgorithm 1 (all-quad by splitting)
  alg6_blossom,  ///< Mesh.Algorithm 6 (Frontal-Delaunay), RecombineAll, Blossom
  alg6_allquad,  ///< the same + Mesh.SubdivisionAlgorithm 1
};

/// True when quadra was built with Gmsh's C++ API.
[[nodiscard]] bool gmsh_available();

/// Gmsh's version string ("4.8.4"), or "" without Gmsh.
[[nodiscard]] std::string gmsh_version();

/// Meshes polygon with Gmsh at mesh size h (polygon units; MeshSizeMin = MeshSizeMax = h and h
/// at every point) with the given setting, single-threaded, in this process (Gmsh's global
/// model is cleared first; not re-entrant). Output: quads and triangles (CCW, as oriented by the
/// sum of their signed areas, so an inverted element stays inverted), boundary lines tagged by
/// input edge. Throws std::runtime_error without Gmsh or when Gmsh fails.
[[nodiscard]] mesh::MixedMesh gmsh_mesh(const geometry::Polygon& polygon, double h,
                                        GmshSetting setting);

}  // namespace quadra::apps
