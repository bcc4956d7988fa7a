#include "doe/surface_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "doe/plot.h"
#include "util/plot_export.h"
#include "util/svg_plot.h"

namespace bpm::doe {
namespace fs = std::filesystem;
namespace {

using Index = Eigen::Index;

// Where the factors off the axes are held: coded values, and the names of the categorical
// levels among them (the panel's title).
struct Slice {
  Eigen::VectorXd coded;
  std::string title;
};

// Every combination of the levels of the categorical factors not in `axes`; continuous ones at 0.
std::vector<Slice> Slices(const std::vector<Factor>& factors, const std::vector<Index>& axes) {
  std::vector<Slice> out{{Eigen::VectorXd::Zero(static_cast<Index>(factors.size())), ""}};
  for (Index f = 0; f < static_cast<Index>(factors.size()); ++f) {
    const Factor& factor = factors[f];
    if (!factor.categorical() || std::count(axes.begin(), axes.end(), f)) continue;
    std::vector<Slice> next;
    for (const Slice& s : out) {
      for (int l = 0; l < factor.levels; ++l) {
        Slice t = s;
        t.coded(f) = factor.LevelCoded(l);
        t.title += (t.title.empty() ? "" : ", ") + factor.labels[l];
        next.push_back(t);
      }
    }
    out = std::move(next);
  }
  return out;
}

// "X3 = 65 deg" for each continuous factor off the axes (at coded 0), for the figure's title.
std::string HeldText(const std::vector<Factor>& factors, const std::vector<Index>& axes) {
  std::string held;
  for (Index f = 0; f < static_cast<Index>(factors.size()); ++f) {
    if (factors[f].categorical() || std::count(axes.begin(), axes.end(), f)) continue;
    held += (held.empty() ? "" : ", ") + factors[f].name + " = " + factors[f].NaturalText(0.0);
  }
  return held.empty() ? "" : " (" + held + ")";
}

// The runs lying on the slice (every held factor at its slice value), as row indices.
std::vector<Index> RunsOn(const DoeData& d, const Slice& s, const std::vector<Index>& axes) {
  std::vector<Index> runs;
  for (Index run = 0; run < d.coded.rows(); ++run) {
    bool on = true;
    for (Index f = 0; f < d.coded.cols(); ++f)
      if (!std::count(axes.begin(), axes.end(), f) && std::abs(d.coded(run, f) - s.coded(f)) > 1e-9)
        on = false;
    if (on) runs.push_back(run);
  }
  return runs;
}

std::string FileSafe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return out;
}

struct PlotContext {
  const Analysis& a;
  const ResponseAnalysis& r;
  const Eigen::VectorXd* measured;  // the response's values per run; null when not in the data
  double Predict(Eigen::VectorXd c) const { return r.Final().fit.Predict(c); }
};

std::string ContourPair(const PlotContext& p, Index i, Index j) {
  const auto& factors = p.a.data.factors;
  ContourPlotOptions o;
  o.title = p.r.name + " over " + factors[i].name + " and " + factors[j].name +
            HeldText(factors, {i, j});
  o.value_label = p.r.name;
  std::vector<ContourPanel> panels;
  for (const Slice& s : Slices(factors, {i, j})) {
    ContourPanel panel{s.title, [&p, s, i, j](double x, double y) {
                         Eigen::VectorXd c = s.coded;
                         c(i) = x;
                         c(j) = y;
                         return p.Predict(c);
                       }, {}};
    for (Index run : RunsOn(p.a.data, s, {i, j}))
      panel.points.emplace_back(p.a.data.coded(run, i), p.a.data.coded(run, j));
    panels.push_back(std::move(panel));
  }
  return ContourPanelsSvg(panels, AxisForFactor(factors[i]), AxisForFactor(factors[j]), o);
}

// Widens [lo, hi] by 8 % on each side so that lines and markers stay off the frame.
void SetCommonYRange(std::vector<plot::Figure>* figures, double lo, double hi) {
  if (!(lo <= hi)) return;
  const double pad = hi > lo ? 0.08 * (hi - lo) : std::max(1.0, std::abs(lo) * 0.1);
  for (auto& f : *figures) f.SetYRange(lo - pad, hi + pad);
}

// Continuous factor x, categorical factor c: the response along x, one panel per level of c.
std::string LinesPerLevel(const PlotContext& p, Index x, Index c) {
  const auto& factors = p.a.data.factors;
  std::vector<plot::Figure> figures;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Slice& s : Slices(factors, {x})) {  // c is held too: one slice per level of it
    std::vector<double> xs, ys, px, py;
    for (int k = 0; k <= 40; ++k) {
      Eigen::VectorXd cc = s.coded;
      cc(x) = -1.0 + k / 20.0;
      xs.push_back(factors[x].ToNatural(cc(x)));
      ys.push_back(p.Predict(cc));
    }
    if (p.measured)
      for (Index run : RunsOn(p.a.data, s, {x})) {
        px.push_back(factors[x].ToNatural(p.a.data.coded(run, x)));
        py.push_back((*p.measured)(run));
      }
    for (double v : ys) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double v : py) lo = std::min(lo, v), hi = std::max(hi, v);
    plot::Figure f(s.title, factors[x].Label(), p.r.name);
    f.SetSize(720, 300).AddLine("fitted", xs, ys);
    if (!px.empty()) f.AddMarkers("runs", px, py);
    figures.push_back(std::move(f));
  }
  SetCommonYRange(&figures, lo, hi);
  const std::string title = p.r.name + " over " + factors[x].name + ", one panel per " +
                            factors[c].name + " level" + HeldText(factors, {x});
  return plot::MultiPanel(figures, title).ToSvg();
}

// Two categorical factors: bars over the levels of j, one panel per level of i.
std::string BarsPerLevel(const PlotContext& p, Index i, Index j) {
  const auto& factors = p.a.data.factors;
  std::vector<plot::Figure> figures;
  double lo = 0.0, hi = 0.0;
  for (const Slice& s : Slices(factors, {j})) {
    std::vector<double> values;
    for (int l = 0; l < factors[j].levels; ++l) {
      Eigen::VectorXd cc = s.coded;
      cc(j) = factors[j].LevelCoded(l);
      values.push_back(p.Predict(cc));
      lo = std::min(lo, values.back()), hi = std::max(hi, values.back());
    }
    plot::Figure f(s.title, factors[j].Label(), p.r.name);
    f.SetSize(720, 300).AddBars("fitted", factors[j].labels, values);
    figures.push_back(std::move(f));
  }
  SetCommonYRange(&figures, lo, hi);
  const std::string title = p.r.name + " over " + factors[j].name + ", one panel per " +
                            factors[i].name + " level" + HeldText(factors, {i, j});
  return plot::MultiPanel(figures, title).ToSvg();
}

std::string PairSvg(const PlotContext& p, Index i, Index j) {
  const auto& factors = p.a.data.factors;
  const bool ci = factors[i].categorical(), cj = factors[j].categorical();
  if (!ci && !cj) return ContourPair(p, i, j);
  if (ci && cj) return BarsPerLevel(p, i, j);
  return ci ? LinesPerLevel(p, j, i) : LinesPerLevel(p, i, j);
}

}  // namespace

std::vector<SurfacePlot> SurfacePlots(const Analysis& a) {
  std::vector<SurfacePlot> plots;
  const auto& factors = a.data.factors;
  const Index k = static_cast<Index>(factors.size());
  for (const auto& r : a.responses) {
    const auto name = std::find(a.data.response_names.begin(), a.data.response_names.end(), r.name);
    const Eigen::VectorXd* measured =
        name == a.data.response_names.end()
            ? nullptr
            : &a.data.responses[static_cast<std::size_t>(name - a.data.response_names.begin())];
    const PlotContext p{a, r, measured};
    for (Index i = 0; i < k; ++i) {
      for (Index j = i + 1; j < k; ++j) {
        plots.push_back({r.name,
                         "contour_" + FileSafe(r.name) + "_" + FileSafe(factors[i].name) + "_" +
                             FileSafe(factors[j].name) + ".svg",
                         PairSvg(p, i, j)});
      }
    }
  }
  return plots;
}

std::vector<fs::path> WriteSurfacePlots(const std::vector<SurfacePlot>& plots,
                                        const fs::path& dir) {
  std::vector<fs::path> paths;
  for (const SurfacePlot& plot : plots) {
    const fs::path svg = dir / plot.file_name;
    plot::SavePlotFiles(plot.svg, svg);  // and .png, .pdf
    paths.push_back(svg);
    if (!plot::ImageExportAvailable()) continue;
    for (const char* ext : {".png", ".pdf"}) paths.push_back(fs::path(svg).replace_extension(ext));
  }
  return paths;
}

std::vector<fs::path> WriteSurfacePlots(const Analysis& a, const fs::path& dir) {
  return WriteSurfacePlots(SurfacePlots(a), dir);
}

}  // namespace bpm::doe
