// report.html: one self-contained file. The charts are cairo's SVG surface output (charts.hpp)
// inlined into the page; the style sheet is inline, with a print style for A4; nothing is
// fetched (no scripts, images, fonts or links).
//
// Inlining several of cairo's SVG documents into one page needs two changes to each: cairo
// names its glyphs and clip paths "glyph0-1", "clip1", ... in every document, and in one HTML
// document an id is global, so each chart's ids (and the references to them) get a prefix of
// their own; and the XML prolog and namespace declarations go, because the HTML parser puts an
// inline <svg> in the SVG namespace by itself (HTML Living Standard, §13.2.6.5 "foreign
// content"), so the page names no URL at all.
#include <cairo-svg.h>
#include <cairo.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "armtracker/exercise_report/report.hpp"
#include "charts.hpp"
#include "report_content.hpp"

namespace armtracker::exercise_report {

namespace {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string replaceAll(const std::string& text, const std::string& from, const std::string& to) {
  std::string out;
  std::size_t done = 0;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, done)) {
    out.append(text, done, at - done).append(to);
    done = at + from.size();
  }
  return out.append(text, done, std::string::npos);
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// One chart as an inline <svg> element whose ids all start with `prefix` (header).
std::string chartSvg(ChartId id, const std::string& prefix, const exercise::ExerciseSummary& summary,
                     const std::vector<exercise::ExerciseSampleRecord>& samples) {
  const ChartSize size = chartSize(id);
  std::string svg;
  {
    const std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
        cairo_svg_surface_create_for_stream(appendToString, &svg, size.width_pt, size.height_pt), cairo_surface_destroy);
    const std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
    drawChart(cr.get(), id, summary, samples);
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw ReportError(std::string("report.html: cairo cannot draw a chart as SVG (") +
                        cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
    }
  }
  svg.erase(0, svg.find("<svg"));
  svg = replaceAll(svg, " xmlns=\"http://www.w3.org/2000/svg\"", "");
  svg = replaceAll(svg, " xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
  svg = replaceAll(svg, "id=\"", "id=\"" + prefix);
  svg = replaceAll(svg, "href=\"#", "href=\"#" + prefix);
  svg = replaceAll(svg, "url(#", "url(#" + prefix);
  const ChartLabels labels = chartLabels(id);
  const std::size_t open_end = svg.find('>') + 1;
  return svg.substr(0, open_end) + "<title>" + escapeHtml(labels.title) + "</title><desc>horizontal axis: " +
         escapeHtml(labels.x_axis) + "; vertical axis: " + escapeHtml(labels.y_axis) + "</desc>" + svg.substr(open_end);
}

// Screen: a column as wide as the A4 text; print: A4 with 15 mm margins (charts.hpp's
// kPageMarginPt), a chart row never split across pages.
constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Verdana, sans-serif; color: #1a1a1a; background: #fff;
       max-width: 180mm; margin: 1.5em auto; padding: 0 1em; font-size: 10.5pt; line-height: 1.35; }
h1 { font-size: 17pt; margin: 0 0 0.4em; border-bottom: 2px solid #0072b2; padding-bottom: 0.2em; }
h2 { font-size: 12.5pt; margin: 1.2em 0 0.4em; }
table { border-collapse: collapse; width: 100%; }
th, td { text-align: left; padding: 0.25em 0.6em 0.25em 0; border-bottom: 1px solid #ddd; vertical-align: top; }
th { border-bottom: 1.5px solid #555; white-space: nowrap; }
td.number { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.facts th { border: none; font-weight: bold; width: 7em; padding-right: 1em; }
table.facts td { border: none; }
td { white-space: nowrap; }
td.note { white-space: normal; }
tr.emphasised td { font-weight: bold; }
tr.emphasised td.note { font-weight: normal; }
p.note { font-size: 8.5pt; color: #444; margin: 0.4em 0; }
div.row { display: flex; gap: 10pt; margin: 0 0 10pt; }
figure { margin: 0; flex: 1 1 0; min-width: 0; }
figure svg { width: 100%; height: auto; display: block; }
@page { size: A4; margin: 15mm; }
@media print {
  body { max-width: none; margin: 0; padding: 0; font-size: 9.5pt; }
  div.row, tr { break-inside: avoid; page-break-inside: avoid; }
  h2 { break-after: avoid; page-break-after: avoid; }
}
)";

}  // namespace

void writeReportHtml(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                     const std::vector<exercise::ExerciseSampleRecord>& samples, const ReportInfo& info) {
  const ReportContent content = reportContent(summary, info);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escapeHtml(content.title)
       << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>" << escapeHtml(content.title) << "</h1>\n";
  html << "<table class=\"facts\">\n";
  for (const auto& [label, value] : content.facts) {
    html << "<tr><th>" << escapeHtml(label) << "</th><td>" << escapeHtml(value) << "</td></tr>\n";
  }
  html << "</table>\n<h2>Results</h2>\n<table class=\"results\">\n<tr>";
  for (const std::string& column : content.columns) html << "<th>" << escapeHtml(column) << "</th>";
  html << "</tr>\n";
  for (const ResultRow& row : content.rows) {
    html << "<tr" << (row.emphasised ? " class=\"emphasised\"" : "") << "><td>" << escapeHtml(row.measure)
         << "</td><td class=\"number\">" << escapeHtml(row.result) << "</td><td>" << escapeHtml(row.normal)
         << "</td><td class=\"note\">" << escapeHtml(row.note) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (const std::string& note : content.notes) html << "<p class=\"note\">" << escapeHtml(note) << "</p>\n";
  html << "<h2>Charts</h2>\n";
  int chart = 0;
  for (const auto& row : chartRows(summary)) {
    html << "<div class=\"row\">\n";
    for (const ChartId id : row) {
      // append, not "c" + to_string(...): GCC 12's -Wrestrict misfires on that operator+ (GCC bug 105329).
      const std::string prefix = std::string("c").append(std::to_string(++chart)).append("-");
      html << "<figure>" << chartSvg(id, prefix, summary, samples) << "</figure>\n";
    }
    html << "</div>\n";
  }
  html << "</body>\n</html>\n";
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << html.str();
  out.flush();
  if (!out) throw ReportError(file.string() + ": cannot write the HTML report (" + std::strerror(errno) + ")");
}

}  // namespace armtracker::exercise_report
