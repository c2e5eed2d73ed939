#pragma once
// Mesh pictures: one cairo drawing on an SVG, PNG or PDF surface.
//
// The mesh is fitted to `size_px` on its longer side plus a margin, y axis up; quads filled
// light (or coloured by scaled Jacobian, with a legend on the right), edges thin, boundary
// segments thick. In SVG every quad is its own <path> element.
#include <filesystem>
#include <ostream>

#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// How write_mesh_picture draws a mesh. Sizes in pixels (SVG/PDF: points).
struct PictureOptions {
  double size_px = 1000.0;         ///< longer side of the mesh's bounding box in the picture
  double margin_px = 20.0;         ///< white border around the mesh
  double edge_width_px = 0.6;      ///< stroke width of interior edges
  double boundary_width_px = 2.0;  ///< stroke width of boundary segments
  bool color_by_quality = false;   ///< fill quads by scaled Jacobian and draw a legend
};

/// The picture formats write_mesh_picture can produce.
enum class PictureFormat { kSvg, kPng, kPdf };

/// The format for a file name by its extension (.svg, .png, .pdf, any case); throws
/// geometry::InputError for another extension.
[[nodiscard]] PictureFormat picture_format(const std::filesystem::path& path);

/// Draws mesh to out in the given format (cairo). Throws std::runtime_error if cairo fails.
void write_mesh_picture(std::ostream& out, PictureFormat format, const QuadMesh& mesh,
                        const PictureOptions& options = {});

/// Draws mesh to path, format chosen by extension (.svg / .png / .pdf), written atomically
/// (temporary file + rename). Throws geometry::InputError for an unknown extension or an
/// unwritable path.
void write_mesh_picture(const std::filesystem::path& path, const QuadMesh& mesh,
                        const PictureOptions& options = {});

/// Shorthand: write_mesh_picture to an .svg path regardless of its extension.
void write_svg(const std::filesystem::path& path, const QuadMesh& mesh,
               const PictureOptions& options = {});

}  // namespace quadra::mesh
