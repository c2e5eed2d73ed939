#pragma once
// The interface of libquadra_gmsh.so (apps/gmsh/gmsh_plugin.cpp), looked up with dlsym by
// apps/gmsh_mesher.cpp. The suffix is the interface's version: a module of another version is
// not found rather than called wrongly. Both sides are built together, so the C++ types passed
// by pointer have one layout.
#include <string>

#include "geometry/polygon.hpp"
#include "mesh/mixed_mesh.hpp"

/// Gmsh's version string ("4.8.4"); initializes Gmsh on first use.
extern "C" const char* quadra_gmsh_version_v2();

/// Meshes *polygon with Gmsh at size h with 2D algorithm `algorithm` (Gmsh's Mesh.Algorithm: 8
/// or 6) and Blossom recombination (all-quad subdivision if allquad) into *out, as
/// quadra::apps::gmsh_mesh documents; false with *error set if Gmsh failed.
extern "C" bool quadra_gmsh_mesh_v2(const quadra::geometry::Polygon* polygon, double h,
                                    int algorithm, bool allquad, quadra::mesh::MixedMesh* out,
                                    std::string* error);

/// Function pointer types of the two entry points.
using QuadraGmshVersionFn = decltype(&quadra_gmsh_version_v2);
using QuadraGmshMeshFn = decltype(&quadra_gmsh_mesh_v2);
