// The plots `doe analyze` writes of each fitted response surface, one file per pair of factors
// (contour_<response>_<A>_<B>.svg), axes named with the factors' names and units. A categorical
// factor (the groove section: arc, scoop, trapezoid) is never interpolated between its levels,
// since a surface between "arc" and "scoop" means nothing:
//   - over two continuous factors: one contour panel per level of each categorical factor held
//     (every combination when there are several), all on one colour scale;
//   - over a continuous and a categorical factor: the response along the continuous factor, one
//     panel per level;
//   - over two categorical factors: bars over the levels of the second, one panel per level of
//     the first.
// Continuous factors off the axes sit at coded 0. Each panel is titled with its level's name.
// Each plot is also written as .png and .pdf beside the .svg (util/plot_export.h) when bpmcal is
// built with librsvg and cairo.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "doe/analysis.h"

namespace bpm::doe {

struct SurfacePlot {
  std::string response;   // the response's name
  std::string file_name;  // contour_<response>_<A>_<B>.svg
  std::string svg;        // the document
};

// Every plot, in the order of the responses and of the factor pairs (A before B).
std::vector<SurfacePlot> SurfacePlots(const Analysis& analysis);

// Writes the plots into dir (each .svg with its .png and .pdf); returns their paths. Throws kIo.
std::vector<std::filesystem::path> WriteSurfacePlots(const std::vector<SurfacePlot>& plots,
                                                     const std::filesystem::path& dir);
std::vector<std::filesystem::path> WriteSurfacePlots(const Analysis& analysis,
                                                     const std::filesystem::path& dir);

}  // namespace bpm::doe
