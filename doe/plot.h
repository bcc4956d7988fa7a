// Response-surface contour maps as SVG, like the paper's Figures 10-11: the fitted response over
// two factors (the others held fixed, usually at coded 0) as filled colour bands with black
// contour lines, a colour legend, axes in natural units and the design points.
//
// The surface is sampled on a regular grid; each grid cell is split into two triangles on which
// the response is linear, so the bands are exact polygons (each triangle clipped against the band
// limits, Sutherland & Hodgman 1974, Comm. ACM 17, 32-42) and the contour lines are the
// "marching triangles" variant of marching squares (Lorensen & Cline 1987, SIGGRAPH 21(4),
// 163-169, in two dimensions), consistent with the bands by construction.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "doe/factor.h"

namespace bpm::doe {

struct ContourAxis {
  std::string label;  // e.g. "GW speed (r/min)"
  double lo = -1.0;   // coded range shown
  double hi = 1.0;
  std::vector<std::pair<double, std::string>> ticks;  // coded position -> label
};

// Ticks at coded -1, -0.5, 0, 0.5, 1 in natural units, or at the levels of a categorical factor.
ContourAxis AxisForFactor(const Factor& factor);

struct ContourPlotOptions {
  int grid = 41;                                  // samples per axis (>= 3)
  int max_levels = 10;                            // at most this many contour levels (1-2-5 steps)
  int width = 620;                                // px
  int height = 480;                               // px
  std::string title;                              // e.g. "Y1 over X1 and X2 (X3 = 0)"
  std::string value_label;                        // legend title, e.g. "Y1 (%)"
  std::vector<std::pair<double, double>> points;  // design points to mark (coded x, y)
};

struct Segment {
  double x0, y0, x1, y1;
};

// The contour segments of level `level` through grid values v(i, j) = v[j * nx + i] at
// x = x_lo + i dx, y = y_lo + j dy (marching triangles; each cell split along its rising diagonal).
std::vector<Segment> ContourSegments(const std::vector<double>& v, int nx, int ny, double x_lo,
                                     double dx, double y_lo, double dy, double level);

// A colour on a blue-to-red scale for t in [0, 1] ("#rrggbb"; ColorBrewer RdYlBu, reversed).
std::string HeatColor(double t);

// The SVG document.
std::string ContourSvg(const std::function<double(double x, double y)>& f, const ContourAxis& x,
                       const ContourAxis& y, const ContourPlotOptions& options);

// One panel of a contour figure: the surface at one level of a categorical factor held fixed
// (titled with the level's name), with the design points that lie on it.
struct ContourPanel {
  std::string title;
  std::function<double(double x, double y)> f;
  std::vector<std::pair<double, double>> points;  // coded x, y
};

// Panels side by side over the same axes with one colour scale and legend, so that the levels
// compare by colour. options.points is ignored (each panel has its own); options.width is the
// width one panel would have alone.
std::string ContourPanelsSvg(const std::vector<ContourPanel>& panels, const ContourAxis& x,
                             const ContourAxis& y, const ContourPlotOptions& options);

}  // namespace bpm::doe
