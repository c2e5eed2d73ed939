// One cairo renderer for every picture writer (mesh, field, DCEL stage, sweep plot).
#include "mesh/io/cairo_render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace quadra::mesh {

namespace {

cairo_status_t to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void check(cairo_status_t s, const char* what) {
  if (s != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(s));
}

}  // namespace

void render_picture(std::ostream& out, PictureFormat format, double width, double height,
                    const std::function<void(cairo_t*)>& draw) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      nullptr, &cairo_surface_destroy);
  switch (format) {
    case PictureFormat::kSvg:
      surface.reset(cairo_svg_surface_create_for_stream(to_stream, &out, width, height));
      break;
    case PictureFormat::kPdf:
      surface.reset(cairo_pdf_surface_create_for_stream(to_stream, &out, width, height));
      break;
    case PictureFormat::kPng:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(width), int(height)));
      break;
  }
  check(cairo_surface_status(surface.get()), "cannot create surface");
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                          &cairo_destroy);
    draw(cr.get());
    check(cairo_status(cr.get()), "drawing failed");
  }
  if (format == PictureFormat::kPng) {
    cairo_surface_flush(surface.get());
    check(cairo_surface_write_to_png_stream(surface.get(), to_stream, &out), "PNG write failed");
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "write failed");
}

}  // namespace quadra::mesh
