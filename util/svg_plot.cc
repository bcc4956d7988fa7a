#include "util/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/xml_escape.h"

namespace bpm::plot {
namespace {

// Panel layout in pixels.
constexpr double kMarginLeft = 78.0;
constexpr double kMarginRight = 16.0;
constexpr double kMarginTopTitle = 34.0;
constexpr double kMarginTopBare = 14.0;
constexpr double kMarginBottom = 52.0;
constexpr double kDocTitleHeight = 30.0;
constexpr double kCharWidth = 7.2;  // rough width of one 12 px character (generous)
constexpr double kMarkerRadius = 2.6;

[[noreturn]] void ThrowInternal(const std::string& message) {
  throw Error(ErrorCategory::kInternal, "svg_plot: " + message);
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

bool Usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

double ToScale(double v, bool log) { return log ? std::log10(v) : v; }

bool IsBarChart(const Figure& f) {
  return std::any_of(f.series().begin(), f.series().end(),
                     [](const Series& s) { return s.style == Style::kBars; });
}

// Fills the unset ends of a fixed/automatic axis range and makes sure lo < hi.
Range ResolveRange(const Axis& axis, Range automatic) {
  Range r{axis.min.value_or(automatic.lo), axis.max.value_or(automatic.hi)};
  if (axis.log && r.lo <= 0.0) r.lo = automatic.lo > 0.0 ? automatic.lo : 1.0;
  if (!(r.lo < r.hi)) r.hi = axis.log ? r.lo * 10.0 : r.lo + 1.0;
  return r;
}

// Everything a panel needs to place data on the page.
class PanelRenderer {
 public:
  PanelRenderer(const Figure& f, double x0, double y0, double w, double h, int id)
      : f_(f), id_(id), bars_(IsBarChart(f)) {
    left_ = x0 + kMarginLeft;
    top_ = y0 + (f.title().empty() ? kMarginTopBare : kMarginTopTitle);
    right_ = x0 + w - kMarginRight;
    bottom_ = y0 + h - kMarginBottom;
    x0_ = x0;
    y0_ = y0;
    ComputeRanges();
  }

  void Render(std::ostringstream& out) {
    out << "<g class=\"panel\">\n";
    DrawTitleAndLabels(out);
    if (has_data_) {  // ticks on an empty panel would be invented numbers
      DrawYTicks(out);
      if (bars_)
        DrawCategories(out);
      else
        DrawXTicks(out);
    }
    out << "<clipPath id=\"bpmplot-clip-" << id_ << "\"><rect x=\"" << Num(left_) << "\" y=\""
        << Num(top_) << "\" width=\"" << Num(right_ - left_) << "\" height=\""
        << Num(bottom_ - top_) << "\"/></clipPath>\n";
    out << "<g clip-path=\"url(#bpmplot-clip-" << id_ << ")\">\n";
    DrawHLines(out);
    DrawVLines(out);
    DrawAllSeries(out);
    out << "</g>\n";
    out << "<rect x=\"" << Num(left_) << "\" y=\"" << Num(top_) << "\" width=\""
        << Num(right_ - left_) << "\" height=\"" << Num(bottom_ - top_)
        << "\" fill=\"none\" stroke=\"#333\"/>\n";
    DrawLegend(out);
    DrawNotes(out);
    out << "</g>\n";
  }

 private:
  void ComputeRanges() {
    std::vector<double> xs, ys;
    for (const Series& s : f_.series()) {
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        const double x = s.style == Style::kBars ? static_cast<double>(i) : s.x[i];
        if (!Usable(x, f_.x_axis().log && !bars_) || !Usable(s.y[i], f_.y_axis().log)) continue;
        xs.push_back(x);
        ys.push_back(s.y[i]);
      }
    }
    has_data_ = !ys.empty();
    for (double y : f_.hlines()) ys.push_back(y);
    for (const auto& v : f_.vlines()) xs.push_back(v.first);
    if (bars_) {
      xr_ = {-0.5, std::max<double>(1.0, static_cast<double>(f_.categories().size())) - 0.5};
      if (!f_.y_axis().log) ys.push_back(0.0);  // bars stand on zero
    } else {
      xr_ = ResolveRange(f_.x_axis(), AutoRange(xs, f_.x_axis().log));
    }
    Range y_auto = AutoRange(ys, f_.y_axis().log);
    // Bars of non-negative values stand on the axis: no padding (nor a -1 tick) below zero.
    if (bars_ && !f_.y_axis().log && !ys.empty() &&
        *std::min_element(ys.begin(), ys.end()) >= 0.0) {
      y_auto.lo = 0.0;
      if (!(y_auto.hi > 0.0)) y_auto.hi = 1.0;
    }
    yr_ = ResolveRange(f_.y_axis(), y_auto);
  }

  bool XLog() const { return f_.x_axis().log && !bars_; }
  bool YLog() const { return f_.y_axis().log; }

  double MapX(double x) const {
    const double a = ToScale(xr_.lo, XLog()), b = ToScale(xr_.hi, XLog());
    return left_ + (ToScale(x, XLog()) - a) / (b - a) * (right_ - left_);
  }
  double MapY(double y) const {
    const double a = ToScale(yr_.lo, YLog()), b = ToScale(yr_.hi, YLog());
    return bottom_ - (ToScale(y, YLog()) - a) / (b - a) * (bottom_ - top_);
  }

  static std::vector<double> Ticks(Range r, bool log) {
    return log ? LogTicks(r.lo, r.hi) : NiceTicks(r.lo, r.hi);
  }
  static double Step(const std::vector<double>& t) {
    return t.size() >= 2 ? std::abs(t[1] - t[0]) : (t.empty() ? 1.0 : std::abs(t[0]));
  }

  void DrawTitleAndLabels(std::ostringstream& out) const {
    const double cx = 0.5 * (left_ + right_), cy = 0.5 * (top_ + bottom_);
    if (!f_.title().empty())
      out << "<text class=\"title\" x=\"" << Num(cx) << "\" y=\"" << Num(y0_ + 22)
          << "\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">"
          << EscapeXml(f_.title()) << "</text>\n";
    out << "<text class=\"xlabel\" x=\"" << Num(cx) << "\" y=\"" << Num(bottom_ + 40)
        << "\" text-anchor=\"middle\" font-size=\"13\">" << EscapeXml(f_.x_axis().label)
        << "</text>\n";
    out << "<text class=\"ylabel\" transform=\"translate(" << Num(x0_ + 18) << "," << Num(cy)
        << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">"
        << EscapeXml(f_.y_axis().label) << "</text>\n";
    if (!has_data_)
      out << "<text class=\"nodata\" x=\"" << Num(cx) << "\" y=\"" << Num(cy)
          << "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#666\">" << EscapeXml(f_.empty_note())
          << "</text>\n";
  }

  void DrawYTicks(std::ostringstream& out) const {
    const std::vector<double> ticks = Ticks(yr_, YLog());
    const double step = Step(ticks);
    for (double t : ticks) {
      const double y = MapY(t);
      out << "<line class=\"grid\" x1=\"" << Num(left_) << "\" y1=\"" << Num(y) << "\" x2=\""
          << Num(right_) << "\" y2=\"" << Num(y) << "\" stroke=\"#e4e4e4\"/>\n";
      out << "<text class=\"ytick\" x=\"" << Num(left_ - 6) << "\" y=\"" << Num(y + 4)
          << "\" text-anchor=\"end\" font-size=\"11\">" << FormatTick(t, step) << "</text>\n";
    }
  }

  void DrawXTicks(std::ostringstream& out) const {
    const std::vector<double> ticks = Ticks(xr_, XLog());
    const double step = Step(ticks);
    for (double t : ticks) {
      const double x = MapX(t);
      out << "<line class=\"grid\" x1=\"" << Num(x) << "\" y1=\"" << Num(top_) << "\" x2=\""
          << Num(x) << "\" y2=\"" << Num(bottom_) << "\" stroke=\"#e4e4e4\"/>\n";
      out << "<text class=\"xtick\" x=\"" << Num(x) << "\" y=\"" << Num(bottom_ + 16)
          << "\" text-anchor=\"middle\" font-size=\"11\">" << FormatTick(t, step) << "</text>\n";
    }
  }

  void DrawCategories(std::ostringstream& out) const {
    const auto& cats = f_.categories();
    std::size_t longest = 0;
    for (const auto& c : cats) longest = std::max(longest, c.size());
    const bool rotate =
        !cats.empty() && longest * kCharWidth > (right_ - left_) / static_cast<double>(cats.size());
    for (std::size_t i = 0; i < cats.size(); ++i) {
      const double x = MapX(static_cast<double>(i)), y = bottom_ + 16;
      out << "<text class=\"xtick\" x=\"" << Num(x) << "\" y=\"" << Num(y) << "\" font-size=\"11\"";
      if (rotate)
        out << " text-anchor=\"end\" transform=\"rotate(-35 " << Num(x) << " " << Num(y) << ")\"";
      else
        out << " text-anchor=\"middle\"";
      out << ">" << EscapeXml(cats[i]) << "</text>\n";
    }
  }

  void DrawHLines(std::ostringstream& out) const {
    for (double y : f_.hlines()) {
      if (!Usable(y, YLog())) continue;
      out << "<line class=\"hline\" x1=\"" << Num(left_) << "\" y1=\"" << Num(MapY(y)) << "\" x2=\""
          << Num(right_) << "\" y2=\"" << Num(MapY(y))
          << "\" stroke=\"#555\" stroke-dasharray=\"2,3\"/>\n";
    }
  }

  void DrawVLines(std::ostringstream& out) const {
    for (const auto& [x, label] : f_.vlines()) {
      if (!Usable(x, XLog())) continue;
      out << "<line class=\"vline\" x1=\"" << Num(MapX(x)) << "\" y1=\"" << Num(top_) << "\" x2=\""
          << Num(MapX(x)) << "\" y2=\"" << Num(bottom_)
          << "\" stroke=\"#555\" stroke-dasharray=\"4,3\"/>\n";
      out << "<text class=\"vline-label\" x=\"" << Num(MapX(x) + 3) << "\" y=\"" << Num(top_ + 12)
          << "\" font-size=\"11\" fill=\"#333\">" << EscapeXml(label) << "</text>\n";
    }
  }

  void DrawAllSeries(std::ostringstream& out) {
    std::size_t bar_index = 0, bar_count = 0;
    for (const Series& s : f_.series()) bar_count += s.style == Style::kBars;
    for (std::size_t k = 0; k < f_.series().size(); ++k) {
      const Series& s = f_.series()[k];
      const std::string color = s.color.empty() ? PaletteColor(k) : s.color;
      if (s.style == Style::kBars) {
        DrawBars(out, s, color, bar_index++, bar_count);
        continue;
      }
      if (s.style != Style::kMarkers) DrawLine(out, s, color);
      if (s.style != Style::kLine) DrawMarkers(out, s, color);
    }
  }

  bool PointUsable(const Series& s, std::size_t i) const {
    return Usable(s.x[i], XLog()) && Usable(s.y[i], YLog());
  }

  // One polyline per run of usable points; a lone point becomes a dot.
  void DrawLine(std::ostringstream& out, const Series& s, const std::string& color) const {
    std::vector<std::string> run;
    auto flush = [&]() {
      if (run.size() == 1) {
        const auto comma = run[0].find(',');
        out << "<circle class=\"dot\" cx=\"" << run[0].substr(0, comma) << "\" cy=\""
            << run[0].substr(comma + 1) << "\" r=\"1.5\" fill=\"" << color << "\"/>\n";
      } else if (run.size() > 1) {
        out << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.6\"";
        if (s.dashed) out << " stroke-dasharray=\"6,4\"";
        out << " points=\"";
        for (std::size_t i = 0; i < run.size(); ++i) out << (i ? " " : "") << run[i];
        out << "\"/>\n";
      }
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (PointUsable(s, i))
        run.push_back(Num(MapX(s.x[i])) + "," + Num(MapY(s.y[i])));
      else
        flush();
    }
    flush();
  }

  void DrawMarkers(std::ostringstream& out, const Series& s, const std::string& color) const {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!PointUsable(s, i)) continue;
      out << "<circle class=\"marker\" cx=\"" << Num(MapX(s.x[i])) << "\" cy=\""
          << Num(MapY(s.y[i])) << "\" r=\"" << kMarkerRadius << "\" fill=\"" << color << "\"/>\n";
    }
  }

  void DrawBars(std::ostringstream& out, const Series& s, const std::string& color,
                std::size_t index, std::size_t count) const {
    const double group = 0.8, width = group / static_cast<double>(count);
    const double base = YLog() ? yr_.lo : std::clamp(0.0, yr_.lo, yr_.hi);
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      if (!Usable(s.y[i], YLog())) continue;
      const double xl = static_cast<double>(i) - 0.5 * group + width * static_cast<double>(index);
      const double px0 = MapX(xl), px1 = MapX(xl + width);
      const double py0 = MapY(s.y[i]), py1 = MapY(base);
      out << "<rect class=\"bar\" x=\"" << Num(px0) << "\" y=\"" << Num(std::min(py0, py1))
          << "\" width=\"" << Num(px1 - px0) << "\" height=\"" << Num(std::abs(py1 - py0))
          << "\" fill=\"" << color << "\"/>\n";
    }
  }

  void DrawLegend(std::ostringstream& out) {
    std::vector<std::pair<std::string, std::size_t>> entries;
    std::size_t longest = 0;
    for (std::size_t k = 0; k < f_.series().size(); ++k) {
      const Series& s = f_.series()[k];
      if (s.name.empty()) continue;
      entries.emplace_back(s.name + (s.y.empty() ? " (no data)" : ""), k);
      longest = std::max(longest, entries.back().first.size());
    }
    if (entries.empty()) return;
    const double w = 34 + kCharWidth * static_cast<double>(longest), row = 16;
    const double h = row * static_cast<double>(entries.size()) + 6;
    const auto [x, y] = LegendCorner(w, h, {});
    legend_box_ = {x, y, w, h};
    out << "<g class=\"legend\"><rect x=\"" << Num(x) << "\" y=\"" << Num(y) << "\" width=\""
        << Num(w) << "\" height=\"" << Num(h)
        << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n";
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const Series& s = f_.series()[entries[e].second];
      const std::string color = s.color.empty() ? PaletteColor(entries[e].second) : s.color;
      const double cy = y + 11 + row * static_cast<double>(e);
      DrawLegendSwatch(out, s, color, x + 6, cy);
      out << "<text x=\"" << Num(x + 30) << "\" y=\"" << Num(cy + 4) << "\" font-size=\"12\">"
          << EscapeXml(entries[e].first) << "</text>\n";
    }
    out << "</g>\n";
  }

  // Data points (and points along line segments) that fall inside the box [x, x+w] x [y, y+h].
  int CoveredPoints(double x, double y, double w, double h) const {
    int n = 0;
    const auto inside = [&](double px, double py) {
      return px >= x && px <= x + w && py >= y && py <= y + h;
    };
    for (const Series& s : f_.series()) {
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        if (s.style == Style::kBars) {
          if (Usable(s.y[i], YLog())) n += inside(MapX(static_cast<double>(i)), MapY(s.y[i]));
          continue;
        }
        if (!PointUsable(s, i)) continue;
        n += inside(MapX(s.x[i]), MapY(s.y[i]));
        if (s.style == Style::kMarkers || i + 1 >= s.y.size() || !PointUsable(s, i + 1)) continue;
        for (int k = 1; k < 8; ++k) {  // along the segment to the next point
          const double a = k / 8.0;
          n += inside(MapX(s.x[i]) * (1 - a) + MapX(s.x[i + 1]) * a,
                      MapY(s.y[i]) * (1 - a) + MapY(s.y[i + 1]) * a);
        }
      }
    }
    return n;
  }

  // The box of the notes (fitted values and the like), in the corner the legend left.
  void DrawNotes(std::ostringstream& out) const {
    if (f_.notes().empty()) return;
    std::size_t longest = 0;
    for (const auto& n : f_.notes()) longest = std::max(longest, n.size());
    const double w = 12 + 6.6 * static_cast<double>(longest), row = 15;
    const double h = row * static_cast<double>(f_.notes().size()) + 6;
    const auto [x, y] = LegendCorner(w, h, legend_box_);
    out << "<g class=\"notes\"><rect x=\"" << Num(x) << "\" y=\"" << Num(y) << "\" width=\""
        << Num(w) << "\" height=\"" << Num(h)
        << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n";
    for (std::size_t k = 0; k < f_.notes().size(); ++k)
      out << "<text class=\"note\" x=\"" << Num(x + 6) << "\" y=\""
          << Num(y + 14 + row * static_cast<double>(k)) << "\" font-size=\"11\">"
          << EscapeXml(f_.notes()[k]) << "</text>\n";
    out << "</g>\n";
  }

  struct Box {
    double x = 0, y = 0, w = 0, h = 0;
    bool Overlaps(double bx, double by, double bw, double bh) const {
      return w > 0 && bx < x + w && x < bx + bw && by < y + h && y < by + bh;
    }
  };

  // The corner (top right, top left, bottom right, bottom left) where a box hides least, away
  // from `taken` (the legend, for the notes).
  std::pair<double, double> LegendCorner(double w, double h, Box taken) const {
    const double xs[] = {right_ - w - 8, left_ + 8}, ys[] = {top_ + 8, bottom_ - h - 8};
    std::pair<double, double> best{xs[0], ys[0]};
    int best_count = -1;
    for (double y : ys)
      for (double x : xs) {
        if (taken.Overlaps(x, y, w, h)) continue;
        const int c = CoveredPoints(x, y, w, h);
        if (best_count < 0 || c < best_count) best = {x, y}, best_count = c;
      }
    return best;
  }

  static void DrawLegendSwatch(std::ostringstream& out, const Series& s, const std::string& color,
                               double x, double cy) {
    if (s.style == Style::kBars) {
      out << "<rect x=\"" << Num(x + 4) << "\" y=\"" << Num(cy - 5) << "\" width=\"12\" "
          << "height=\"10\" fill=\"" << color << "\"/>\n";
      return;
    }
    if (s.style != Style::kMarkers) {
      out << "<line x1=\"" << Num(x) << "\" y1=\"" << Num(cy) << "\" x2=\"" << Num(x + 20)
          << "\" y2=\"" << Num(cy) << "\" stroke=\"" << color << "\" stroke-width=\"1.6\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
    }
    if (s.style != Style::kLine) {
      out << "<circle cx=\"" << Num(x + 10) << "\" cy=\"" << Num(cy) << "\" r=\"" << kMarkerRadius
          << "\" fill=\"" << color << "\"/>\n";
    }
  }

  const Figure& f_;
  int id_;
  bool bars_;
  bool has_data_ = false;
  Box legend_box_;
  double x0_, y0_, left_, top_, right_, bottom_;
  Range xr_, yr_;
};

std::string RenderDocument(const std::vector<Figure>& panels, const std::string& title) {
  int width = 0;
  double height = title.empty() ? 0.0 : kDocTitleHeight;
  for (const Figure& f : panels) {
    width = std::max(width, f.width());
    height += f.height();
  }
  if (panels.empty()) width = 720, height = std::max(height, 100.0);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
      << Num(height) << "\" viewBox=\"0 0 " << width << " " << Num(height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double y = 0.0;
  if (!title.empty()) {
    out << "<text class=\"doctitle\" x=\"" << Num(width / 2.0)
        << "\" y=\"21\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">"
        << EscapeXml(title) << "</text>\n";
    y = kDocTitleHeight;
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    PanelRenderer(panels[i], 0.0, y, width, panels[i].height(), static_cast<int>(i)).Render(out);
    y += panels[i].height();
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace

// ---- Figure ---------------------------------------------------------------------------------

Figure::Figure(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)) {
  x_.label = std::move(x_label);
  y_.label = std::move(y_label);
}

Figure& Figure::SetTitle(std::string title) {
  title_ = std::move(title);
  return *this;
}
Figure& Figure::SetXLabel(std::string label) {
  x_.label = std::move(label);
  return *this;
}
Figure& Figure::SetYLabel(std::string label) {
  y_.label = std::move(label);
  return *this;
}
Figure& Figure::SetXLog(bool log) {
  x_.log = log;
  return *this;
}
Figure& Figure::SetYLog(bool log) {
  y_.log = log;
  return *this;
}

Figure& Figure::SetXRange(double min, double max) {
  x_.min = min;
  x_.max = max;
  return *this;
}

Figure& Figure::SetYRange(double min, double max) {
  y_.min = min;
  y_.max = max;
  return *this;
}

Figure& Figure::SetSize(int width_px, int height_px) {
  if (width_px < 200 || height_px < 120) ThrowInternal("figure smaller than 200 x 120 px");
  width_ = width_px;
  height_ = height_px;
  return *this;
}

Figure& Figure::AddSeries(Series series) {
  if (series.style == Style::kBars) {
    if (categories_.empty()) categories_.resize(series.y.size());
    if (series.y.size() != categories_.size())
      ThrowInternal("bar series '" + series.name + "' has " + std::to_string(series.y.size()) +
                    " values for " + std::to_string(categories_.size()) + " categories");
  } else if (series.x.size() != series.y.size()) {
    ThrowInternal("series '" + series.name + "' has " + std::to_string(series.x.size()) +
                  " x values but " + std::to_string(series.y.size()) + " y values");
  }
  series_.push_back(std::move(series));
  return *this;
}

Figure& Figure::AddLine(const std::string& name, std::vector<double> x, std::vector<double> y) {
  return AddSeries({name, std::move(x), std::move(y), Style::kLine, "", false});
}

Figure& Figure::AddMarkers(const std::string& name, std::vector<double> x, std::vector<double> y) {
  return AddSeries({name, std::move(x), std::move(y), Style::kMarkers, "", false});
}

Figure& Figure::AddBars(const std::string& name, std::vector<std::string> categories,
                        std::vector<double> values) {
  if (categories.size() != values.size())
    ThrowInternal("bar series '" + name + "' has " + std::to_string(values.size()) +
                  " values for " + std::to_string(categories.size()) + " categories");
  const bool first = std::none_of(series_.begin(), series_.end(),
                                  [](const Series& s) { return s.style == Style::kBars; });
  if (first) categories_ = std::move(categories);
  return AddSeries({name, {}, std::move(values), Style::kBars, "", false});
}

Figure& Figure::AddHLine(double y) {
  hlines_.push_back(y);
  return *this;
}

Figure& Figure::AddVLine(double x, std::string label) {
  vlines_.emplace_back(x, std::move(label));
  return *this;
}

Figure& Figure::AddNote(std::string line) {
  notes_.push_back(std::move(line));
  return *this;
}

Figure& Figure::SetEmptyNote(std::string note) {
  empty_note_ = note.empty() ? "no data" : std::move(note);
  return *this;
}

std::string Figure::ToSvg() const { return RenderDocument({*this}, ""); }

void Figure::Save(const std::filesystem::path& path) const { WriteTextAtomically(path, ToSvg()); }

// ---- MultiPanel -----------------------------------------------------------------------------

MultiPanel::MultiPanel(std::vector<Figure> panels, std::string title)
    : panels_(std::move(panels)), title_(std::move(title)) {}

MultiPanel& MultiPanel::Add(Figure panel) {
  panels_.push_back(std::move(panel));
  return *this;
}

std::string MultiPanel::ToSvg() const { return RenderDocument(panels_, title_); }

void MultiPanel::Save(const std::filesystem::path& path) const {
  WriteTextAtomically(path, ToSvg());
}

// ---- Text and colours -----------------------------------------------------------------------

const std::string& PaletteColor(std::size_t i) {
  static const std::vector<std::string> kPalette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#000000", "#999999"};
  return kPalette[i % kPalette.size()];
}

}  // namespace bpm::plot
