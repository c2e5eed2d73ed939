#pragma once
// One cairo renderer for every picture writer: surface by format, draw, encode, check.
#include <cairo.h>

#include <functional>
#include <ostream>

#include "mesh/io/svg_writer.hpp"  // PictureFormat

namespace quadra::mesh {

/// Creates a width × height (points; pixels for PNG) surface of the given format, runs draw on
/// it and writes the encoded picture to out. Throws std::runtime_error naming the cairo status
/// when the surface, the drawing or the write fails.
void render_picture(std::ostream& out, PictureFormat format, double width, double height,
                    const std::function<void(cairo_t*)>& draw);

}  // namespace quadra::mesh
