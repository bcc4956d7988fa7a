#include "util/plot_export.h"

#include <cmath>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/partial_file.h"

#ifdef BPMCAL_HAVE_RSVG
#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>
#endif

namespace bpm::plot {

#ifdef BPMCAL_HAVE_RSVG
namespace {

// cairo's stream writer: appends to a std::string, so the file is written atomically at the end.
cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& why) {
  ThrowIo("cannot render " + path.string() + ": " + why);
}

// Draws the SVG onto the surface, whose size is (w, h) px.
void Draw(RsvgHandle* svg, cairo_surface_t* surface, double w, double h,
          const std::filesystem::path& path) {
  cairo_t* cr = cairo_create(surface);
  const RsvgRectangle viewport{0.0, 0.0, w, h};
  GError* error = nullptr;
  const bool ok = rsvg_handle_render_document(svg, cr, &viewport, &error);
  cairo_destroy(cr);
  if (!ok) {
    const std::string why = error ? error->message : "librsvg failed";
    if (error) g_error_free(error);
    Fail(path, why);
  }
}

}  // namespace

bool ImageExportAvailable() { return true; }

std::string RenderSvg(const std::string& svg, ImageFormat format, const std::string& path) {
  GError* error = nullptr;
  RsvgHandle* handle = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()),
                                                 svg.size(), &error);
  if (!handle) {
    const std::string why = error ? error->message : "not an SVG document";
    if (error) g_error_free(error);
    Fail(path, why);
  }
  double w = 0.0, h = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &w, &h) || !(w > 0 && h > 0)) {
    g_object_unref(handle);
    Fail(path, "the SVG has no width and height");
  }
  std::string bytes;
  cairo_surface_t* surface =
      format == ImageFormat::kPng
          ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(w)),
                                       static_cast<int>(std::ceil(h)))
          : cairo_pdf_surface_create_for_stream(AppendBytes, &bytes, w * 0.75, h * 0.75);
  try {
    if (format == ImageFormat::kPdf) {
      // A PDF page is in points (1/72 in), the SVG in CSS pixels (1/96 in).
      cairo_surface_set_device_scale(surface, 0.75, 0.75);
      // No creation date (cairo drops an unparsable one): a rerun or a resumed run writes the
      // same bytes, as every other file of a run folder.
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
    }
    Draw(handle, surface, w, h, path);
    if (format == ImageFormat::kPng) {
      if (cairo_surface_write_to_png_stream(surface, AppendBytes, &bytes) != CAIRO_STATUS_SUCCESS)
        Fail(path, "cairo could not encode the PNG");
    }
    cairo_surface_finish(surface);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
      Fail(path, cairo_status_to_string(cairo_surface_status(surface)));
  } catch (...) {
    cairo_surface_destroy(surface);
    g_object_unref(handle);
    throw;
  }
  cairo_surface_destroy(surface);
  g_object_unref(handle);
  return bytes;
}

#else

bool ImageExportAvailable() { return false; }

std::string RenderSvg(const std::string&, ImageFormat, const std::string& path) {
  ThrowIo("cannot render " + path + ": bpmcal was built without librsvg and cairo");
}

#endif

void RenderSvgFile(const std::string& svg, const std::filesystem::path& path, ImageFormat format) {
  WriteTextAtomically(path, RenderSvg(svg, format, path.string()));
}

std::vector<std::filesystem::path> PlotFiles(const std::filesystem::path& svg_path) {
  std::vector<std::filesystem::path> files{svg_path};
  if (!ImageExportAvailable()) return files;
  for (const char* ext : {".png", ".pdf"})
    files.push_back(std::filesystem::path(svg_path).replace_extension(ext));
  return files;
}

void SavePlotFiles(const std::string& svg, const std::filesystem::path& svg_path,
                   bool as_partial) {
  for (const std::filesystem::path& file : PlotFiles(svg_path)) {
    const std::filesystem::path to = as_partial ? PartialPath(file) : file;
    if (file.extension() == ".svg")
      WriteTextAtomically(to, svg);
    else
      RenderSvgFile(svg, to, file.extension() == ".png" ? ImageFormat::kPng : ImageFormat::kPdf);
  }
}

}  // namespace bpm::plot
