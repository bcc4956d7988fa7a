// A small builder for the self-contained HTML reports (report.html of calibrate and doe analyze):
// headings, paragraphs, preformatted text, tables and SVG plots inlined into the page, one inline
// style sheet, no script and no reference to any other file or address, so that the one file can
// be mailed, archived or opened offline and shows everything. Every text given to it is escaped
// (& < > " '), so file names and command lines from the user stay text; SVG documents are taken
// as markup (they come from util/svg_plot.h and doe/plot.h, which escape their own labels) and
// their ids get a per-figure prefix so that two inlined plots never share a clip path.
//
//   bpm::html::Document doc("Calibration report");
//   doc.Heading(2, "Parameters").AddTable(table).Svg(fit_svg, "Measured and fitted force");
//   doc.Save(dir / "report.html");
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bpm::html {

// text with & < > " ' replaced by their entities.
std::string Escape(const std::string& text);

struct Table {
  std::string caption;                         // optional, shown above the table
  std::vector<std::string> header;             // column names
  std::vector<std::vector<std::string>> rows;  // cells as text (escaped when written)
  std::vector<std::string> row_class;          // optional CSS class per row ("bad", "fixed")
};

class Document {
 public:
  explicit Document(std::string title);

  Document& Heading(int level, const std::string& text);  // level 1..4
  Document& Paragraph(const std::string& text, const std::string& css_class = "");
  Document& Preformatted(const std::string& text);
  Document& AddTable(const Table& table);
  // An SVG document inlined (an XML declaration or DOCTYPE before <svg is dropped), with a
  // caption under it. An SVG that references another file or address is refused (kInternal).
  Document& Svg(const std::string& svg, const std::string& caption);

  std::string ToHtml() const;
  // Writes ToHtml() atomically (util/atomic_file.h); throws bpm::Error kIo.
  void Save(const std::filesystem::path& path) const;

 private:
  std::string title_;
  std::string body_;
  int figures_ = 0;
};

}  // namespace bpm::html
