#pragma once
// The report's charts, each drawn onto a cairo context in points (1/72 in) with its top-left
// corner at the user-space origin; the caller picks the surface (SVG for report.html, PDF for
// report.pdf, an image for plot.png) and places the chart with cairo_translate. Every chart has
// a title, labelled axes with units and a legend:
//   joint angles over time, one chart each for shoulder flexion(+)/extension(−), shoulder
//     abduction(+)/adduction(−) and elbow flexion, with the normal range (range_of_motion.hpp)
//     as a shaded band;
//   the wrist path in G from above (x right, y forward) and from the side (y forward, z up),
//     with the torso outline, the shoulder, and the targets (reach) or the exercise path (path),
//     both on one scale, 2.4 (l_u + l_f) across;
//   reach: reach time per target as bars, missed targets marked, the time limit as a line;
//   path: deviation over time with the tolerance as a band.
// Which charts a session shows, and in which rows, is chartRows(): the HTML, the PDF and the PNG
// all lay them out from it.
#include <cairo.h>

#include <vector>

#include "armtracker/exercise/session.hpp"

namespace armtracker::exercise_report {

enum class ChartId {
  kFlexionExtension,
  kAbductionAdduction,
  kElbowFlexion,
  kTopView,
  kSideView,
  kReachTimes,
  kPathDeviation
};

struct ChartSize {
  double width_pt = 0.0;
  double height_pt = 0.0;
};

// A4 (210 × 297 mm) in points, and the width the charts fill between 15 mm margins.
inline constexpr double kA4WidthPt = 595.28;
inline constexpr double kA4HeightPt = 841.89;
inline constexpr double kPageMarginPt = 42.52;
inline constexpr double kContentWidthPt = kA4WidthPt - 2.0 * kPageMarginPt;
// Gap between two charts of one row, pt.
inline constexpr double kChartGapPt = 10.0;

// A chart's title and axis labels (units in parentheses), as drawn; report.html repeats them as
// the inline SVG's <title> and <desc> for screen readers and text search.
struct ChartLabels {
  const char* title;
  const char* x_axis;
  const char* y_axis;
};
ChartLabels chartLabels(ChartId id);

ChartSize chartSize(ChartId id);
// The charts of this session's report, row by row (a row's charts side by side).
std::vector<std::vector<ChartId>> chartRows(const exercise::ExerciseSummary& summary);
void drawChart(cairo_t* cr, ChartId id, const exercise::ExerciseSummary& summary,
               const std::vector<exercise::ExerciseSampleRecord>& samples);
// One row of chartRows(): its charts side by side, kChartGapPt apart, from the origin; the
// row's height, pt.
double rowHeight_pt(const std::vector<ChartId>& row);
void drawChartRow(cairo_t* cr, const std::vector<ChartId>& row, const exercise::ExerciseSummary& summary,
                  const std::vector<exercise::ExerciseSampleRecord>& samples);

// Text in DejaVu Sans at size_pt with its baseline's left end at (x, y); `anchor` 0 = left,
// 0.5 = centred, 1 = right aligned. Returns the text's advance width, pt. The PDF's header and
// table use it too.
double drawText(cairo_t* cr, const std::string& text, double x, double y, double size_pt, bool bold = false,
                double anchor = 0.0);

}  // namespace armtracker::exercise_report
