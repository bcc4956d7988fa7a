// PNG and PDF copies of an SVG plot (util/svg_plot.h), rendered from the SVG document itself by
// librsvg through cairo: one drawing code, so the three files cannot disagree. Built without
// librsvg/cairo (Debian librsvg2-dev, libcairo2-dev; scripts/setup installs them), only the SVG
// is written and ImageExportAvailable() says so.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bpm::plot {

enum class ImageFormat { kPng, kPdf };

bool ImageExportAvailable();

// The SVG rendered as a PNG (its pixel size) or a PDF (one page, its size at 96 px per inch),
// written atomically. Throws bpm::Error kIo when it cannot be rendered or written, or when
// image export is not available.
void RenderSvgFile(const std::string& svg, const std::filesystem::path& path, ImageFormat format);

// The SVG rendered as a PNG or PDF, its bytes (what RenderSvgFile writes). `path` names the plot
// in an error. Throws bpm::Error kIo when it cannot be rendered or export is not available.
std::string RenderSvg(const std::string& svg, ImageFormat format, const std::string& path);

// The files of one plot: svg_path and, when image export is available, its .png and .pdf.
std::vector<std::filesystem::path> PlotFiles(const std::filesystem::path& svg_path);

// Writes svg to svg_path and, when image export is available, the same drawing as .png and .pdf
// beside it (mass_flow.svg -> mass_flow.png, mass_flow.pdf): the files of PlotFiles(svg_path).
// With `as_partial`, each is written under its PartialPath (util/partial_file.h) for the caller
// to rename with the rest of its run folder.
void SavePlotFiles(const std::string& svg, const std::filesystem::path& svg_path,
                   bool as_partial = false);

}  // namespace bpm::plot
