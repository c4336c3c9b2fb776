// report.pdf: A4 pages from cairo's PDF surface: the title, the facts and the results table
// (report_content.hpp) on the first page, then the chart rows (charts.hpp), each kept whole on
// one page, a new page begun when the next row does not fit.
#include <cairo-pdf.h>
#include <cairo.h>

#include <memory>
#include <sstream>

#include "armtracker/exercise_report/report.hpp"
#include "charts.hpp"
#include "report_content.hpp"

namespace armtracker::exercise_report {

namespace {

constexpr double kBodySizePt = 9.0, kNoteSizePt = 7.5;

// Words of text in lines no wider than width_pt at size_pt.
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, double width_pt, double size_pt) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    cairo_text_extents_t extents;
    cairo_text_extents(cr, longer.c_str(), &extents);
    if (extents.x_advance > width_pt && !line.empty()) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The title, facts, table and notes from the page's top margin; returns the y below them, pt.
double drawFirstPageText(cairo_t* cr, const ReportContent& content) {
  const double x0 = kPageMarginPt, x1 = kA4WidthPt - kPageMarginPt;
  double y = kPageMarginPt + 16.0;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  drawText(cr, content.title, x0, y, 17.0, true);
  y += 7.0;
  cairo_set_source_rgb(cr, 0.0, 0.447, 0.698);
  cairo_rectangle(cr, x0, y, x1 - x0, 1.5);
  cairo_fill(cr);
  y += 16.0;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (const auto& [label, value] : content.facts) {
    drawText(cr, label, x0, y, kBodySizePt, true);
    drawText(cr, value, x0 + 70.0, y, kBodySizePt);
    y += 13.0;
  }
  y += 10.0;
  drawText(cr, "Results", x0, y, 12.0, true);
  y += 16.0;
  // Columns: measure, result (right aligned at its end), normal, note (wrapped).
  const double column_x[] = {x0, x0 + 185.0, x0 + 195.0, x0 + 295.0};
  const double note_width_pt = x1 - column_x[3];
  drawText(cr, content.columns[0], column_x[0], y, kBodySizePt, true);
  drawText(cr, content.columns[1], column_x[1], y, kBodySizePt, true, 1.0);
  drawText(cr, content.columns[2], column_x[2], y, kBodySizePt, true);
  drawText(cr, content.columns[3], column_x[3], y, kBodySizePt, true);
  y += 4.0;
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x1, y);
  cairo_stroke(cr);
  for (const ResultRow& row : content.rows) {
    y += 12.0;
    drawText(cr, row.measure, column_x[0], y, kBodySizePt, row.emphasised);
    drawText(cr, row.result, column_x[1], y, kBodySizePt, row.emphasised, 1.0);
    drawText(cr, row.normal, column_x[2], y, kBodySizePt, row.emphasised);
    const std::vector<std::string> lines = wrap(cr, row.note, note_width_pt, kBodySizePt);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      drawText(cr, lines[i], column_x[3], y + 11.0 * static_cast<double>(i), kBodySizePt);
    }
    y += 11.0 * static_cast<double>(lines.size() > 1 ? lines.size() - 1 : 0) + 4.0;
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_set_line_width(cr, 0.5);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  }
  y += 14.0;
  cairo_set_source_rgb(cr, 0.27, 0.27, 0.27);
  for (const std::string& note : content.notes) {
    for (const std::string& line : wrap(cr, note, x1 - x0, kNoteSizePt)) {
      drawText(cr, line, x0, y, kNoteSizePt);
      y += 9.5;
    }
    y += 3.0;
  }
  return y;
}

}  // namespace

void writeReportPdf(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                    const std::vector<exercise::ExerciseSampleRecord>& samples, const ReportInfo& info) {
  const std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_pdf_surface_create(file.c_str(), kA4WidthPt, kA4HeightPt), cairo_surface_destroy);
  const ReportContent content = reportContent(summary, info);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, content.title.c_str());
  {
    const std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
    double y_pt = drawFirstPageText(cr.get(), content) + kChartGapPt;
    for (const auto& row : chartRows(summary)) {
      if (y_pt + rowHeight_pt(row) > kA4HeightPt - kPageMarginPt) {
        cairo_show_page(cr.get());
        y_pt = kPageMarginPt;
      }
      cairo_save(cr.get());
      cairo_translate(cr.get(), kPageMarginPt, y_pt);
      drawChartRow(cr.get(), row, summary, samples);
      cairo_restore(cr.get());
      y_pt += rowHeight_pt(row) + kChartGapPt;
    }
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw ReportError(file.string() + ": cannot write the PDF report (" +
                      cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
  }
}

}  // namespace armtracker::exercise_report
