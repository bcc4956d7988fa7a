// Small dependency-free SVG plots for run folders and reports: line/marker series, grouped bar
// charts, a legend, 1-2-5 axis ticks, automatic padded ranges, optional log axes, and several
// panels stacked vertically (a fit above its residuals). Non-finite values are skipped: a NaN in
// a line series breaks the line into separate pieces, an empty series draws nothing and its
// legend entry says "(no data)". A panel with no usable point at all draws no ticks (an axis
// invented for nothing, such as -1..1, reads as data) and says in its plot area why it is empty:
// SetEmptyNote("no granule has landed on the ground yet (t = 0.02 s)"), "no data" by default.
//
//   bpm::plot::Figure fit("Uniaxial compression", "Time (s)", "Force (N)");
//   fit.AddLine("experiment", t, f_exp);
//   fit.AddMarkers("simulation", t, f_sim);
//   bpm::plot::Figure res("", "Time (s)", "Residual (N)");
//   res.AddLine("residual", t, r).AddHLine(0.0);
//   bpm::plot::MultiPanel({fit, res}).Save(dir / "fit.svg");
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "util/plot_axis.h"

namespace bpm::plot {

enum class Style { kLine, kMarkers, kLineAndMarkers, kBars };

struct Series {
  std::string name;       // legend entry; an empty name is left out of the legend
  std::vector<double> x;  // data coordinate; for bars: ignored (category index)
  std::vector<double> y;  // data coordinate
  Style style = Style::kLine;
  std::string color;    // any SVG colour; empty: the next colour of the palette
  bool dashed = false;  // dashed line (e.g. a simulation over an experiment)
};

struct Axis {
  std::string label;          // with its unit, e.g. "Time (s)"
  bool log = false;           // log10 scale; values <= 0 are skipped
  std::optional<double> min;  // fixed lower end; otherwise automatic with padding
  std::optional<double> max;  // fixed upper end; otherwise automatic with padding
};

// One plot panel. On a bar chart (any kBars series) the x axis is categorical: category i sits
// at x = i, so a line series drawn over bars uses the category index as x.
class Figure {
 public:
  Figure() = default;
  Figure(std::string title, std::string x_label, std::string y_label);

  Figure& SetTitle(std::string title);
  Figure& SetXLabel(std::string label);
  Figure& SetYLabel(std::string label);
  Figure& SetXLog(bool log = true);
  Figure& SetYLog(bool log = true);
  Figure& SetXRange(double min, double max);
  Figure& SetYRange(double min, double max);
  Figure& SetSize(int width_px, int height_px);  // default 720 x 440

  Figure& AddSeries(Series series);
  Figure& AddLine(const std::string& name, std::vector<double> x, std::vector<double> y);
  Figure& AddMarkers(const std::string& name, std::vector<double> x, std::vector<double> y);
  // A bar series; the categories of the first bar series label the x axis. Several bar series
  // of the same length are drawn as grouped bars.
  Figure& AddBars(const std::string& name, std::vector<std::string> categories,
                  std::vector<double> values);
  // A thin horizontal reference line across the panel (e.g. zero under residuals).
  Figure& AddHLine(double y);
  // What is missing and why, drawn in the plot area when no series has a usable point.
  Figure& SetEmptyNote(std::string note);
  // A thin vertical line at x with a short label at its top (a feature of a curve).
  Figure& AddVLine(double x, std::string label);
  // A line of text in a box in the corner the legend leaves free (e.g. fitted values).
  Figure& AddNote(std::string line);

  const std::string& title() const { return title_; }
  const Axis& x_axis() const { return x_; }
  const Axis& y_axis() const { return y_; }
  const std::vector<Series>& series() const { return series_; }
  const std::vector<std::string>& categories() const { return categories_; }
  const std::vector<double>& hlines() const { return hlines_; }
  const std::string& empty_note() const { return empty_note_; }
  const std::vector<std::pair<double, std::string>>& vlines() const { return vlines_; }
  const std::vector<std::string>& notes() const { return notes_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // A complete SVG document.
  std::string ToSvg() const;
  // Writes ToSvg() to path atomically (util/atomic_file.h); throws bpm::Error kIo.
  void Save(const std::filesystem::path& path) const;

 private:
  std::string title_;
  Axis x_;
  Axis y_;
  std::vector<Series> series_;
  std::vector<std::string> categories_;
  std::vector<double> hlines_;
  std::string empty_note_ = "no data";
  std::vector<std::pair<double, std::string>> vlines_;
  std::vector<std::string> notes_;
  int width_ = 720;
  int height_ = 440;
};

// Panels stacked top to bottom in one SVG, all as wide as the widest panel.
class MultiPanel {
 public:
  MultiPanel() = default;
  explicit MultiPanel(std::vector<Figure> panels, std::string title = "");

  MultiPanel& Add(Figure panel);
  std::string ToSvg() const;
  void Save(const std::filesystem::path& path) const;

 private:
  std::vector<Figure> panels_;
  std::string title_;
};

// The colour of the i-th series when none is given (Okabe-Ito, colour-blind safe).
const std::string& PaletteColor(std::size_t i);


}  // namespace bpm::plot
