// plot.png: the report's charts (charts.hpp) in their rows, on one cairo image surface at
// kPngPixelsPerPt, with a white background.
#include <cairo.h>

#include <cmath>
#include <memory>

#include "armtracker/exercise_report/report.hpp"
#include "charts.hpp"

namespace armtracker::exercise_report {

namespace {

// 2 px per pt: a chart the width of an A4 page's text is about 1000 px wide.
constexpr double kPngPixelsPerPt = 2.0;

}  // namespace

void writePlotPng(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                  const std::vector<exercise::ExerciseSampleRecord>& samples) {
  const auto rows = chartRows(summary);
  double height_pt = kChartGapPt;
  for (const auto& row : rows) height_pt += rowHeight_pt(row) + kChartGapPt;
  const double width_pt = kContentWidthPt + 2.0 * kChartGapPt;
  const std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(width_pt * kPngPixelsPerPt)),
                                 static_cast<int>(std::ceil(height_pt * kPngPixelsPerPt))),
      cairo_surface_destroy);
  const std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_scale(cr.get(), kPngPixelsPerPt, kPngPixelsPerPt);
  cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr.get());
  cairo_translate(cr.get(), kChartGapPt, kChartGapPt);
  for (const auto& row : rows) {
    drawChartRow(cr.get(), row, summary, samples);
    cairo_translate(cr.get(), 0.0, rowHeight_pt(row) + kChartGapPt);
  }
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), file.c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw ReportError(file.string() + ": cannot write the plot PNG (" + cairo_status_to_string(status) + ")");
  }
}

}  // namespace armtracker::exercise_report
