// PNG and PDF copies of an SVG plot (util/svg_plot.h), rendered from the SVG document itself by
// librsvg through cairo: one drawing code, so the three files cannot disagree. Built without
// librsvg/cairo (Debian librsvg2-dev, libcairo2-dev; scripts/setup installs them), only the SVG
// is written and ImageExportAvailable() says so.
#pragma once

#include <filesystem>
#include <string>

namespace bpm::plot {

enum class ImageFormat { kPng, kPdf };

bool ImageExportAvailable();

// The SVG rendered as a PNG (its pixel size) or a PDF (one page, its size at 96 px per inch),
// written atomically. Throws bpm::Error kIo when it cannot be rendered or written, or when
// image export is not available.
void RenderSvgFile(const std::string& svg, const std::filesystem::path& path, ImageFormat format);

// Writes svg to svg_path and, when image export is available, the same drawing as .png and .pdf
// beside it (mass_flow.svg -> mass_flow.png, mass_flow.pdf).
void SavePlotFiles(const std::string& svg, const std::filesystem::path& svg_path);

}  // namespace bpm::plot
