#include "doe/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "util/svg_plot.h"
#include "util/xml_escape.h"

namespace bpm::doe {
namespace {

struct Vertex {
  double x, y, v;  // coded position and the response there
};
using Polygon = std::vector<Vertex>;

// Sutherland-Hodgman against one half-space of the linear response: keeps sign * (v - c) >= 0.
Polygon ClipByValue(const Polygon& in, double c, double sign) {
  Polygon out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vertex& a = in[i];
    const Vertex& b = in[(i + 1) % in.size()];
    const double da = sign * (a.v - c), db = sign * (b.v - c);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), c});
    }
  }
  return out;
}

struct Frame {
  double left, top, w, h;  // plot area in px
  double x_lo, x_hi, y_lo, y_hi;
  double Px(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * w; }
  double Py(double y) const { return top + h - (y - y_lo) / (y_hi - y_lo) * h; }
};

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void AppendPolygon(std::string* d, const Polygon& p, const Frame& fr) {
  if (p.size() < 3) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    d->append(i == 0 ? "M" : "L").append(Num(fr.Px(p[i].x))).append(" ").append(Num(fr.Py(p[i].y)));
  }
  *d += "Z";
}

// The two triangles of grid cell (i, j), split along the rising diagonal.
std::array<Polygon, 2> CellTriangles(const std::vector<double>& v, int nx, int i, int j,
                                     double x_lo, double dx, double y_lo, double dy) {
  auto at = [&](int a, int b) {
    return Vertex{x_lo + a * dx, y_lo + b * dy, v[static_cast<std::size_t>(b) * nx + a]};
  };
  return {Polygon{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
          Polygon{at(i, j), at(i + 1, j + 1), at(i, j + 1)}};
}

std::string Bands(const std::vector<double>& v, int nx, int ny, double dx, double dy,
                  const std::vector<double>& edges, const Frame& fr) {
  const std::size_t nb = edges.size() - 1;
  std::vector<std::string> paths(nb);
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      for (const Polygon& tri : CellTriangles(v, nx, i, j, fr.x_lo, dx, fr.y_lo, dy)) {
        for (std::size_t b = 0; b < nb; ++b) {
          const Polygon part = ClipByValue(ClipByValue(tri, edges[b], 1.0), edges[b + 1], -1.0);
          AppendPolygon(&paths[b], part, fr);
        }
      }
    }
  }
  std::string out;
  for (std::size_t b = 0; b < nb; ++b) {
    if (paths[b].empty()) continue;
    const std::string color = HeatColor((b + 0.5) / nb);
    // A hairline stroke of the fill colour hides the anti-aliasing seams between polygons.
    out += "<path fill=\"";
    out += color;
    out += "\" stroke=\"";
    out += color;
    out += "\" stroke-width=\"0.6\" stroke-linejoin=\"round\" d=\"";
    out += paths[b];
    out += "\"/>\n";
  }
  return out;
}

std::string Lines(const std::vector<double>& v, int nx, int ny, double dx, double dy,
                  const std::vector<double>& levels, double step, const Frame& fr) {
  std::string out;
  for (double level : levels) {
    const auto segs = ContourSegments(v, nx, ny, fr.x_lo, dx, fr.y_lo, dy, level);
    if (segs.empty()) continue;
    std::string d;
    for (const auto& s : segs) {
      d.append("M").append(Num(fr.Px(s.x0))).append(" ").append(Num(fr.Py(s.y0)));
      d.append("L").append(Num(fr.Px(s.x1))).append(" ").append(Num(fr.Py(s.y1)));
    }
    out += "<path fill=\"none\" stroke=\"#222\" stroke-width=\"0.9\" d=\"" + d + "\"/>\n";
    const Segment& mid = segs[segs.size() / 2];  // label one segment of each line
    const double lx = fr.Px(0.5 * (mid.x0 + mid.x1)), ly = fr.Py(0.5 * (mid.y0 + mid.y1));
    out += "<text x=\"" + Num(lx) + "\" y=\"" + Num(ly) +
           "\" font-size=\"10\" "
           "text-anchor=\"middle\" dominant-baseline=\"middle\" stroke=\"white\" "
           "stroke-width=\"3\" paint-order=\"stroke\">" +
           plot::FormatTick(level, step) + "</text>\n";
  }
  return out;
}

std::string Text(double x, double y, const std::string& text, const std::string& extra) {
  return "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" font-size=\"12\" " + extra + ">" +
         EscapeXml(text) + "</text>\n";
}

// y_label: false on the panels right of the first, which share its y axis.
std::string AxesAndTicks(const ContourAxis& x, const ContourAxis& y, const Frame& fr,
                         bool y_label) {
  std::string out = "<rect x=\"" + Num(fr.left) + "\" y=\"" + Num(fr.top) + "\" width=\"" +
                    Num(fr.w) + "\" height=\"" + Num(fr.h) + "\" fill=\"none\" stroke=\"#000\"/>\n";
  for (const auto& [pos, label] : x.ticks) {
    const double px = fr.Px(pos), py = fr.top + fr.h;
    out += "<line x1=\"" + Num(px) + "\" y1=\"" + Num(py) + "\" x2=\"" + Num(px) + "\" y2=\"" +
           Num(py + 5) + "\" stroke=\"#000\"/>\n";
    out += Text(px, py + 18, label, "text-anchor=\"middle\"");
  }
  for (const auto& [pos, label] : y.ticks) {
    const double py = fr.Py(pos);
    out += "<line x1=\"" + Num(fr.left - 5) + "\" y1=\"" + Num(py) + "\" x2=\"" + Num(fr.left) +
           "\" y2=\"" + Num(py) + "\" stroke=\"#000\"/>\n";
    out += Text(fr.left - 8, py + 4, label, "text-anchor=\"end\"");
  }
  out += Text(fr.left + fr.w / 2, fr.top + fr.h + 40, x.label, "text-anchor=\"middle\"");
  if (!y_label) return out;
  const double yx = 18, yy = fr.top + fr.h / 2;
  out += Text(yx, yy, y.label,
              "text-anchor=\"middle\" transform=\"rotate(-90 " + Num(yx) + " " + Num(yy) + ")\"");
  return out;
}

std::string Legend(const std::vector<double>& edges, double step, const Frame& fr,
                   const std::string& title) {
  const std::size_t nb = edges.size() - 1;
  const double x = fr.left + fr.w + 24, w = 18, h = fr.h / nb;
  std::string out = Text(x, fr.top - 8, title, "");
  for (std::size_t b = 0; b < nb; ++b) {
    const double y = fr.top + fr.h - (b + 1) * h;
    out += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" +
           Num(h) + "\" fill=\"" + HeatColor((b + 0.5) / nb) +
           "\" stroke=\"#444\" "
           "stroke-width=\"0.5\"/>\n";
    if (b > 0) out += Text(x + w + 4, y + h + 4, plot::FormatTick(edges[b], step), "");
  }
  return out;
}

// v(i, j) = f(x_lo + i dx, y_lo + j dy), stored at j n + i.
std::vector<double> SampleGrid(const std::function<double(double, double)>& f,
                               const ContourAxis& x, const ContourAxis& y, int n, double dx,
                               double dy) {
  std::vector<double> v(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i)
      v[static_cast<std::size_t>(j) * n + i] = f(x.lo + i * dx, y.lo + j * dy);
  }
  return v;
}

std::string Points(const std::vector<std::pair<double, double>>& points, const Frame& fr) {
  std::string out;
  for (const auto& [px, py] : points) {
    out += "<circle cx=\"" + Num(fr.Px(px)) + "\" cy=\"" + Num(fr.Py(py)) +
           "\" r=\"3.5\" fill=\"#d00\" stroke=\"white\" stroke-width=\"1\"/>\n";
  }
  return out;
}

}  // namespace

std::vector<Segment> ContourSegments(const std::vector<double>& v, int nx, int ny, double x_lo,
                                     double dx, double y_lo, double dy, double level) {
  std::vector<Segment> segs;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      for (const Polygon& tri : CellTriangles(v, nx, i, j, x_lo, dx, y_lo, dy)) {
        std::vector<std::pair<double, double>> cross;  // where v crosses level on an edge
        for (int e = 0; e < 3; ++e) {
          const Vertex& a = tri[e];
          const Vertex& b = tri[(e + 1) % 3];
          if ((a.v >= level) == (b.v >= level)) continue;  // "above" is v >= level
          const double t = (level - a.v) / (b.v - a.v);
          cross.emplace_back(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
        }
        if (cross.size() == 2) {
          segs.push_back({cross[0].first, cross[0].second, cross[1].first, cross[1].second});
        }
      }
    }
  }
  return segs;
}

std::string HeatColor(double t) {
  // ColorBrewer "RdYlBu" (Harrower & Brewer 2003), 10 classes, reversed: blue low, red high.
  static const int kColors[10][3] = {
      {49, 54, 149},   {69, 117, 180}, {116, 173, 209}, {171, 217, 233}, {224, 243, 248},
      {254, 224, 144}, {253, 174, 97}, {244, 109, 67},  {215, 48, 39},   {165, 0, 38}};
  const double s = std::clamp(t, 0.0, 1.0) * 9.0;
  const int i = std::min(8, static_cast<int>(s));
  const double u = s - i;
  char buf[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<int>(std::lround(kColors[i][c] + u * (kColors[i + 1][c] - kColors[i][c])));
  }
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

ContourAxis AxisForFactor(const Factor& f) {
  ContourAxis axis;
  axis.label = f.Label();
  if (f.categorical()) {
    for (int l = 0; l < f.levels; ++l) axis.ticks.emplace_back(f.LevelCoded(l), f.labels[l]);
    return axis;
  }
  for (double c : {-1.0, -0.5, 0.0, 0.5, 1.0}) axis.ticks.emplace_back(c, f.NaturalText(c));
  return axis;
}

std::string ContourSvg(const std::function<double(double, double)>& f, const ContourAxis& x,
                       const ContourAxis& y, const ContourPlotOptions& o) {
  return ContourPanelsSvg({ContourPanel{"", f, o.points}}, x, y, o);
}

std::string ContourPanelsSvg(const std::vector<ContourPanel>& panels, const ContourAxis& x,
                             const ContourAxis& y, const ContourPlotOptions& o) {
  const int n = std::max(3, o.grid);
  const double dx = (x.hi - x.lo) / (n - 1), dy = (y.hi - y.lo) / (n - 1);
  std::vector<std::vector<double>> grids;
  for (const ContourPanel& p : panels) grids.push_back(SampleGrid(p.f, x, y, n, dx, dy));
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (const auto& v : grids) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    vmin = std::min(vmin, *lo);
    vmax = std::max(vmax, *hi);
  }
  std::vector<double> levels = plot::NiceTicks(vmin, vmax, o.max_levels);
  levels.erase(std::remove_if(levels.begin(), levels.end(),
                              [&](double l) { return l <= vmin || l >= vmax; }),
               levels.end());
  const double step = levels.size() >= 2 ? levels[1] - levels[0] : std::max(vmax - vmin, 1e-12);
  std::vector<double> edges{vmin - 1.0};  // outer bands reach beyond the data
  edges.insert(edges.end(), levels.begin(), levels.end());
  edges.push_back(vmax + 1.0);
  const bool titled = std::any_of(panels.begin(), panels.end(),
                                  [](const ContourPanel& p) { return !p.title.empty(); });
  const double pw = o.width - 200.0, gap = 70.0, top = titled ? 58.0 : 40.0;
  const double np = static_cast<double>(std::max<std::size_t>(1, panels.size()));
  const double width = 80.0 + np * pw + (np - 1) * gap + 120.0, height = o.height + top - 40.0;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(width) << "\" height=\""
      << Num(height) << "\" viewBox=\"0 0 " << Num(width) << " " << Num(height)
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << Text(width / 2.0, 22, o.title, "text-anchor=\"middle\" font-weight=\"bold\"");
  Frame fr{};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    fr = Frame{80.0 + k * (pw + gap), top, pw, o.height - 110.0, x.lo, x.hi, y.lo, y.hi};
    if (!panels[k].title.empty())
      svg << Text(fr.left + fr.w / 2, top - 10, panels[k].title,
                  "class=\"panel-title\" text-anchor=\"middle\"");
    svg << Bands(grids[k], n, n, dx, dy, edges, fr) << Lines(grids[k], n, n, dx, dy, levels, step, fr)
        << AxesAndTicks(x, y, fr, k == 0) << Points(panels[k].points, fr);
  }
  svg << Legend(edges, step, fr, o.value_label) << "</svg>\n";
  return svg.str();
}

}  // namespace bpm::doe
