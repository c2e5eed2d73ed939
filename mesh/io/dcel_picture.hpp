#pragma once
// Pictures of a DCEL as it is mid-pipeline: general polygonal faces (holes too), not only quads.
//
// Faces are filled lightly by size class (4 nodes / 6–10 nodes, the template sizes / larger or
// with holes), every edge is drawn once, boundary edges thick, nodes as dots: input vertices
// large and dark, boundary sub-nodes small and dark, interior nodes (Steiner and fill nodes)
// small and orange. A title line (the caller's title, then the face and node counts) and a
// legend line (the classes with their counts) sit above the drawing. Layout, sizes and formats
// as for mesh pictures (svg_writer.hpp): `size_px` on the longer side plus the margin, y up.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "mesh/dcel.hpp"
#include "mesh/io/svg_writer.hpp"

namespace quadra::mesh {

/// Size class of a face in DCEL pictures.
enum class FaceSizeClass {
  kQuad,      ///< 4 nodes, no holes: finished
  kTemplate,  ///< at most 10 nodes, no holes: filled by a template (6, 8, 10 nodes)
  kLarger,    ///< more than 10 nodes, or with inner (hole) cycles
};

/// The class of a face with outer_nodes nodes on its outer cycle and inner_cycles holes.
[[nodiscard]] FaceSizeClass face_size_class(std::uint32_t outer_nodes, std::size_t inner_cycles);

/// What a DCEL picture shows, counted: live faces by class and nodes with edges by kind.
struct DcelPictureCounts {
  std::uint32_t faces = 0;           ///< live bounded faces
  std::uint32_t nodes = 0;           ///< nodes with at least one edge
  std::uint32_t quad_faces = 0;      ///< faces of FaceSizeClass::kQuad
  std::uint32_t template_faces = 0;  ///< faces of FaceSizeClass::kTemplate
  std::uint32_t larger_faces = 0;    ///< faces of FaceSizeClass::kLarger
  std::uint32_t input_vertices = 0;  ///< boundary nodes where the input edge (tag) changes
  std::uint32_t boundary_nodes = 0;  ///< other boundary nodes (sub-nodes, Steiner nodes on it)
  std::uint32_t interior_nodes = 0;  ///< nodes off the boundary (Steiner and fill nodes)
};

/// Counts what write_dcel_picture draws. An input vertex is a boundary node whose two boundary
/// edges carry different boundary tags (different input edges), or, where both are untagged
/// (kNoTag), where the boundary turns. O(total size).
[[nodiscard]] DcelPictureCounts dcel_picture_counts(const Dcel& dcel);

/// Draws dcel to out in the given format (cairo); the title line reads "TITLE: F faces,
/// N nodes" (only the counts when title is empty). options.color_by_quality is ignored. Throws
/// std::runtime_error if cairo fails.
void write_dcel_picture(std::ostream& out, PictureFormat format, const Dcel& dcel,
                        const std::string& title, const PictureOptions& options = {});

/// The same to path, format by extension (.svg / .png / .pdf), written atomically (temporary
/// file + rename). Throws geometry::InputError for an unknown extension or an unwritable path.
void write_dcel_picture(const std::filesystem::path& path, const Dcel& dcel,
                        const std::string& title, const PictureOptions& options = {});

}  // namespace quadra::mesh
