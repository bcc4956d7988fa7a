#include "util/html_report.h"

#include <regex>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/xml_escape.h"

namespace bpm::html {
namespace {

// Black on white, tables with rules, plots no wider than the page; rows marked "bad" (not
// determined, not reproduced) in red and "fixed" in grey.
constexpr const char* kStyle =
    "body{font-family:Helvetica,Arial,sans-serif;margin:24px;color:#111;background:#fff;"
    "max-width:1150px}"
    "h1{font-size:22px}h2{font-size:18px;margin-top:28px;border-bottom:1px solid #ccc}"
    "h3{font-size:15px}"
    "table{border-collapse:collapse;margin:8px 0 16px 0;font-size:13px}"
    "caption{text-align:left;font-weight:bold;padding:4px 0}"
    "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left}"
    "th{background:#eee}td.num{text-align:right;white-space:nowrap;font-variant-numeric:tabular-nums}"
    "tr.bad td{color:#b00000}tr.fixed td{color:#666}"
    "pre{background:#f4f4f4;padding:8px;white-space:pre-wrap;word-break:break-all;"
    "font-size:12px}"
    "p.good{color:#006000;font-weight:bold}p.bad{color:#b00000;font-weight:bold}"
    "figure{margin:12px 0}figure svg{max-width:100%;height:auto}"
    "figcaption{font-size:13px;color:#333}";

bool LooksNumeric(const std::string& s) {
  static const std::regex number(R"(^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*(%|\*{1,2})?$)");
  return std::regex_match(s, number) || s.rfind("< 0.", 0) == 0;
}

// The SVG from its <svg element on, its ids and the references to them prefixed with `prefix`.
std::string InlineSvg(const std::string& svg, const std::string& prefix) {
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos)
    throw Error(ErrorCategory::kInternal, "html report: a figure is not an SVG document");
  std::string body = svg.substr(start);
  static const std::regex external(R"re(\b(href|src)\s*=\s*["'](?!#))re");
  if (std::regex_search(body, external))
    throw Error(ErrorCategory::kInternal,
                "html report: a figure references another file; reports are self-contained");
  body = std::regex_replace(body, std::regex(R"re(\bid="([^"]*)")re"), "id=\"" + prefix + "$1\"");
  body = std::regex_replace(body, std::regex(R"re(url\(#([^)]*)\))re"), "url(#" + prefix + "$1)");
  body =
      std::regex_replace(body, std::regex(R"re(href="#([^"]*)")re"), "href=\"#" + prefix + "$1\"");
  return body;
}

}  // namespace

std::string Escape(const std::string& text) { return EscapeXml(text); }

Document::Document(std::string title) : title_(std::move(title)) {}

Document& Document::Heading(int level, const std::string& text) {
  level = level < 1 ? 1 : level > 4 ? 4 : level;
  const std::string tag = "h" + std::to_string(level);
  body_ += "<" + tag + ">" + Escape(text) + "</" + tag + ">\n";
  return *this;
}

Document& Document::Paragraph(const std::string& text, const std::string& css_class) {
  body_ += (css_class.empty() ? "<p>" : "<p class=\"" + Escape(css_class) + "\">") + Escape(text) +
           "</p>\n";
  return *this;
}

Document& Document::Preformatted(const std::string& text) {
  body_ += "<pre>" + Escape(text) + "</pre>\n";
  return *this;
}

Document& Document::AddTable(const Table& t) {
  std::ostringstream out;
  out << "<table>\n";
  if (!t.caption.empty()) out << "<caption>" << Escape(t.caption) << "</caption>\n";
  if (!t.header.empty()) {
    out << "<tr>";
    for (const auto& h : t.header) out << "<th>" << Escape(h) << "</th>";
    out << "</tr>\n";
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string cls = r < t.row_class.size() ? t.row_class[r] : "";
    out << (cls.empty() ? "<tr>" : "<tr class=\"" + Escape(cls) + "\">");
    for (const auto& cell : t.rows[r])
      out << (LooksNumeric(cell) ? "<td class=\"num\">" : "<td>") << Escape(cell) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
  body_ += out.str();
  return *this;
}

Document& Document::Svg(const std::string& svg, const std::string& caption) {
  const std::string prefix = "fig" + std::to_string(++figures_) + "-";
  body_ += "<figure>\n" + InlineSvg(svg, prefix);
  if (!caption.empty()) body_ += "<figcaption>" + Escape(caption) + "</figcaption>\n";
  body_ += "</figure>\n";
  return *this;
}

std::string Document::ToHtml() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         Escape(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
         Escape(title_) + "</h1>\n" + body_ + "</body>\n</html>\n";
}

void Document::Save(const std::filesystem::path& path) const {
  WriteTextAtomically(path, ToHtml());
}

}  // namespace bpm::html
