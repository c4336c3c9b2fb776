#include "charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/exercise/body_model.hpp"

namespace armtracker::exercise_report {

namespace {

using exercise::ExerciseSampleRecord;
using exercise::ExerciseSummary;

struct Rgb {
  double r, g, b;
};
// Okabe & Ito's colour-blind safe palette (2008, "Color universal design"), and greys.
constexpr Rgb kBlue{0.0, 0.447, 0.698}, kOrange{0.902, 0.624, 0.0}, kGreen{0.0, 0.620, 0.451};
constexpr Rgb kVermillion{0.835, 0.369, 0.0}, kPurple{0.800, 0.475, 0.655}, kBlack{0.1, 0.1, 0.1};
constexpr Rgb kGrey{0.55, 0.55, 0.55}, kGridGrey{0.88, 0.88, 0.88}, kTextGrey{0.25, 0.25, 0.25};
// A normal-range or tolerance band: the series' colour at this opacity.
constexpr double kBandAlpha = 0.13;

constexpr double kTitleSizePt = 10.5, kLabelSizePt = 8.0, kTickSizePt = 7.5;

void setColour(cairo_t* cr, const Rgb& c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// Plot area inside a chart: room for the title and legend above, the tick labels and axis
// labels left and below.
struct Frame {
  double x0, y0, x1, y1;  // pt, y down
  double lo_x, hi_x, lo_y, hi_y;
  double px(double x) const { return x0 + (x - lo_x) / (hi_x - lo_x) * (x1 - x0); }
  double py(double y) const { return y1 - (y - lo_y) / (hi_y - lo_y) * (y1 - y0); }
};

// A tick step of 1, 2 or 5 × 10^k giving about `ticks` intervals over span.
double niceStep(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string formatTick(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-9 * step ? 0.0 : v);
  return buf;
}

void drawTitle(cairo_t* cr, const std::string& title) {
  setColour(cr, kBlack);
  drawText(cr, title, 0.0, 13.0, kTitleSizePt, true);
}

struct LegendEntry {
  std::string label;
  Rgb colour;
  enum Kind { kLine, kBand, kCircle, kBar, kDashed } kind;
};

// One row of swatches and labels under the title.
void drawLegend(cairo_t* cr, const std::vector<LegendEntry>& entries, double y) {
  double x = 0.0;
  for (const LegendEntry& e : entries) {
    switch (e.kind) {
      case LegendEntry::kLine:
      case LegendEntry::kDashed:
        setColour(cr, e.colour);
        cairo_set_line_width(cr, 2.0);
        if (e.kind == LegendEntry::kDashed) {
          const double dash[] = {4.0, 2.5};
          cairo_set_dash(cr, dash, 2, 0.0);
        }
        cairo_move_to(cr, x, y - 3.0);
        cairo_line_to(cr, x + 16.0, y - 3.0);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0.0);
        break;
      case LegendEntry::kBand:
        setColour(cr, e.colour, 2.0 * kBandAlpha);
        cairo_rectangle(cr, x, y - 7.0, 16.0, 8.0);
        cairo_fill(cr);
        break;
      case LegendEntry::kCircle:
        setColour(cr, e.colour);
        cairo_set_line_width(cr, 1.5);
        cairo_arc(cr, x + 8.0, y - 3.0, 4.0, 0.0, 2.0 * kPi);
        cairo_stroke(cr);
        break;
      case LegendEntry::kBar:
        setColour(cr, e.colour);
        cairo_rectangle(cr, x + 3.0, y - 8.0, 10.0, 9.0);
        cairo_fill(cr);
        break;
    }
    setColour(cr, kTextGrey);
    x += 20.0 + drawText(cr, e.label, x + 20.0, y, kLabelSizePt) + 12.0;
  }
}

// Grid, ticks and tick labels every step along each axis, the axis labels, the frame.
void drawAxes(cairo_t* cr, const Frame& f, double step_x, double step_y, const std::string& x_label,
              const std::string& y_label) {
  cairo_set_line_width(cr, 0.5);
  setColour(cr, kGridGrey);
  for (double x = std::ceil(f.lo_x / step_x - 1e-9) * step_x; x <= f.hi_x + 1e-9 * step_x; x += step_x) {
    cairo_move_to(cr, f.px(x), f.y0);
    cairo_line_to(cr, f.px(x), f.y1);
  }
  for (double y = std::ceil(f.lo_y / step_y - 1e-9) * step_y; y <= f.hi_y + 1e-9 * step_y; y += step_y) {
    cairo_move_to(cr, f.x0, f.py(y));
    cairo_line_to(cr, f.x1, f.py(y));
  }
  cairo_stroke(cr);
  setColour(cr, kTextGrey);
  for (double x = std::ceil(f.lo_x / step_x - 1e-9) * step_x; x <= f.hi_x + 1e-9 * step_x; x += step_x) {
    drawText(cr, formatTick(x, step_x), f.px(x), f.y1 + 10.0, kTickSizePt, false, 0.5);
  }
  for (double y = std::ceil(f.lo_y / step_y - 1e-9) * step_y; y <= f.hi_y + 1e-9 * step_y; y += step_y) {
    drawText(cr, formatTick(y, step_y), f.x0 - 3.0, f.py(y) + 2.5, kTickSizePt, false, 1.0);
  }
  drawText(cr, x_label, 0.5 * (f.x0 + f.x1), f.y1 + 22.0, kLabelSizePt, false, 0.5);
  cairo_save(cr);
  cairo_translate(cr, f.x0 - 30.0, 0.5 * (f.y0 + f.y1));
  cairo_rotate(cr, -0.5 * kPi);
  drawText(cr, y_label, 0.0, 0.0, kLabelSizePt, false, 0.5);
  cairo_restore(cr);
  setColour(cr, kGrey);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
  cairo_stroke(cr);
}

void clipTo(cairo_t* cr, const Frame& f) {
  cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
  cairo_clip(cr);
}

// Plot area margins inside a chart, pt: title and legend above, ticks and labels around.
constexpr double kPlotTopPt = 38.0, kPlotLeftPt = 46.0, kPlotRightPt = 8.0, kPlotBottomPt = 28.0;

// ---- time charts -------------------------------------------------------------------------

struct Series {
  std::string label;
  Rgb colour;
  double (*value)(const ExerciseSampleRecord&);
};
struct BandEdge {
  double value;
  std::string label;  // written just inside the band at that edge
};
struct TimeChart {
  double lo, hi, step;
  std::vector<Series> series;
  Rgb band_colour;
  std::string band_label;  // empty = no band
  double band_lo = 0.0, band_hi = 0.0;
  std::vector<BandEdge> edges;
};

void drawTimeChart(cairo_t* cr, const TimeChart& c, const ChartLabels& labels, const ChartSize& size,
                   const ExerciseSummary& s, const std::vector<ExerciseSampleRecord>& samples) {
  drawTitle(cr, labels.title);
  std::vector<LegendEntry> legend;
  for (const Series& series : c.series) legend.push_back({series.label, series.colour, LegendEntry::kLine});
  if (!c.band_label.empty()) legend.push_back({c.band_label, c.band_colour, LegendEntry::kBand});
  drawLegend(cr, legend, 27.0);
  const double span_s = s.duration_s > 0.0 ? s.duration_s : 1.0;
  const Frame f{kPlotLeftPt, kPlotTopPt, size.width_pt - kPlotRightPt, size.height_pt - kPlotBottomPt,
                0.0, span_s, c.lo, c.hi};
  drawAxes(cr, f, niceStep(span_s, 10), c.step, labels.x_axis, labels.y_axis);
  cairo_save(cr);
  clipTo(cr, f);
  if (!c.band_label.empty()) {
    setColour(cr, c.band_colour, kBandAlpha);
    cairo_rectangle(cr, f.x0, f.py(c.band_hi), f.x1 - f.x0, f.py(c.band_lo) - f.py(c.band_hi));
    cairo_fill(cr);
    for (const BandEdge& e : c.edges) {
      setColour(cr, c.band_colour);
      cairo_set_line_width(cr, 0.8);
      const double dash[] = {3.0, 2.0};
      cairo_set_dash(cr, dash, 2, 0.0);
      cairo_move_to(cr, f.x0, f.py(e.value));
      cairo_line_to(cr, f.x1, f.py(e.value));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
      // Inside the band: below its upper edge, above its lower one.
      const bool upper = e.value >= 0.5 * (c.band_lo + c.band_hi);
      drawText(cr, e.label, f.x1 - 4.0, f.py(e.value) + (upper ? 9.0 : -3.0), kTickSizePt, false, 1.0);
    }
  }
  setColour(cr, kGrey);
  cairo_set_line_width(cr, 0.6);
  if (c.lo < 0.0 && c.hi > 0.0) {
    cairo_move_to(cr, f.x0, f.py(0.0));
    cairo_line_to(cr, f.x1, f.py(0.0));
    cairo_stroke(cr);
  }
  cairo_set_line_width(cr, 1.3);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Series& series : c.series) {
    setColour(cr, series.colour);
    bool pen_down = false;
    for (const ExerciseSampleRecord& r : samples) {
      const double v = series.value(r);
      if (!std::isfinite(v)) {
        pen_down = false;
        continue;
      }
      const double x = f.px(r.t_s - s.start_t_s), y = f.py(std::clamp(v, c.lo - 1.0 * c.step, c.hi + c.step));
      pen_down ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
      pen_down = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

std::string degrees(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f°", v);
  return buf;
}

TimeChart timeChart(ChartId id, const ExerciseSummary& s, const std::vector<ExerciseSampleRecord>& samples) {
  using namespace exercise;
  switch (id) {
    case ChartId::kFlexionExtension:
      return {-90.0,
              210.0,
              30.0,
              {{"flexion / extension", kBlue, [](const ExerciseSampleRecord& r) { return r.flexion_extension_deg; }}},
              kBlue,
              "normal range (AAOS 1965)",
              -kNormalExtensionDeg,
              kNormalFlexionDeg,
              {{kNormalFlexionDeg, "normal flexion " + degrees(kNormalFlexionDeg)},
               {-kNormalExtensionDeg, "normal extension " + degrees(kNormalExtensionDeg)}}};
    case ChartId::kAbductionAdduction:
      return {-90.0,
              210.0,
              30.0,
              {{"abduction / adduction", kGreen, [](const ExerciseSampleRecord& r) { return r.abduction_adduction_deg; }}},
              kGreen,
              "normal abduction (AAOS 1965; adduction: no agreed value)",
              0.0,
              kNormalAbductionDeg,
              {{kNormalAbductionDeg, "normal abduction " + degrees(kNormalAbductionDeg)}}};
    case ChartId::kElbowFlexion:
      return {-30.0,
              180.0,
              30.0,
              {{"elbow flexion", kPurple, [](const ExerciseSampleRecord& r) { return r.elbow_flexion_deg; }}},
              kPurple,
              "normal range (AAOS 1965)",
              0.0,
              kNormalElbowFlexionDeg,
              {{kNormalElbowFlexionDeg, "normal flexion " + degrees(kNormalElbowFlexionDeg)}}};
    default: {  // kPathDeviation: 0 up to the largest deviation, at least twice the tolerance
      const double tolerance_mm = 1e3 * s.tolerance_m;
      double max_mm = 2.0 * tolerance_mm;
      for (const auto& r : samples) {
        if (std::isfinite(r.deviation_m)) max_mm = std::max(max_mm, 1e3 * r.deviation_m);
      }
      const double step_mm = niceStep(max_mm, 6);
      char tolerance[48];
      std::snprintf(tolerance, sizeof tolerance, "tolerance %.0f mm", tolerance_mm);
      return {0.0,
              std::ceil(max_mm / step_mm) * step_mm,
              step_mm,
              {{"deviation", kVermillion, [](const ExerciseSampleRecord& r) { return 1e3 * r.deviation_m; }}},
              kGreen,
              "within tolerance",
              0.0,
              tolerance_mm,
              {{tolerance_mm, tolerance}}};
    }
  }
}

// ---- the wrist path in G ---------------------------------------------------------------

void drawWristView(cairo_t* cr, bool from_above, const ChartSize& size, const ExerciseSummary& s,
                   const std::vector<ExerciseSampleRecord>& samples) {
  const int u = from_above ? 0 : 1;  // horizontal axis of G: x (above) or y (side)
  const int v = from_above ? 1 : 2;  // vertical axis: y (above) or z (side)
  const ChartLabels labels = chartLabels(from_above ? ChartId::kTopView : ChartId::kSideView);
  drawTitle(cr, labels.title);
  std::vector<LegendEntry> legend{{"wrist", kOrange, LegendEntry::kLine}};
  if (s.path) legend.push_back({"exercise path", kBlue, LegendEntry::kLine});
  if (!s.targets.empty()) {
    legend.push_back({"touched", kGreen, LegendEntry::kCircle});
    legend.push_back({"missed", kVermillion, LegendEntry::kCircle});
    legend.push_back({"not reached", kGrey, LegendEntry::kCircle});
  }
  drawLegend(cr, legend, 27.0);
  const double reach_m = exercise::armReach_m(s.config.geometry);
  const double span_m = 2.4 * reach_m;
  const double side = exercise::lateralSign(s.config.geometry.side);
  // Square plot area: one metre is as long across as up.
  const double edge_pt = std::min(size.width_pt - kPlotLeftPt - kPlotRightPt, size.height_pt - kPlotTopPt - kPlotBottomPt);
  // The view centred a little lateral to the shoulder (above) so that the torso fits as well.
  const double cu = from_above ? 0.1 * side * reach_m : 0.0, cv = 0.0;
  const Frame f{kPlotLeftPt, kPlotTopPt, kPlotLeftPt + edge_pt, kPlotTopPt + edge_pt,
                cu - 0.5 * span_m, cu + 0.5 * span_m, cv - 0.5 * span_m, cv + 0.5 * span_m};
  drawAxes(cr, f, 0.2, 0.2, labels.x_axis, labels.y_axis);
  cairo_save(cr);
  clipTo(cr, f);
  const exercise::BodyModel body;
  setColour(cr, kGrey);
  cairo_set_line_width(cr, 1.0);
  const double cx = -side * body.shoulder_half_width_m;
  if (from_above) {  // the torso's ellipse (body_model.hpp)
    cairo_save(cr);
    cairo_translate(cr, f.px(cx), f.py(0.0));
    cairo_scale(cr, body.torso_half_width_m / (f.hi_x - f.lo_x) * (f.x1 - f.x0),
                body.torso_half_depth_m / (f.hi_y - f.lo_y) * (f.y1 - f.y0));
    cairo_arc(cr, 0.0, 0.0, 1.0, 0.0, 2.0 * kPi);
    cairo_restore(cr);
  } else {  // the torso from the side: its depth × its height
    cairo_rectangle(cr, f.px(-body.torso_half_depth_m), f.py(body.torso_top_m),
                    f.px(body.torso_half_depth_m) - f.px(-body.torso_half_depth_m),
                    f.py(body.torso_bottom_m) - f.py(body.torso_top_m));
  }
  cairo_stroke(cr);
  drawText(cr, "torso", f.px(from_above ? cx : 0.0), f.py(from_above ? 0.0 : body.torso_bottom_m) + (from_above ? 3.0 : -4.0),
           kTickSizePt, false, 0.5);
  // The shoulder, G's origin.
  setColour(cr, kBlack);
  cairo_move_to(cr, f.px(0.0) - 5.0, f.py(0.0));
  cairo_line_to(cr, f.px(0.0) + 5.0, f.py(0.0));
  cairo_move_to(cr, f.px(0.0), f.py(0.0) - 5.0);
  cairo_line_to(cr, f.px(0.0), f.py(0.0) + 5.0);
  cairo_stroke(cr);
  drawText(cr, "shoulder", f.px(0.0) + 4.0, f.py(0.0) + 12.0, kTickSizePt);
  if (s.path) {
    setColour(cr, kBlue);
    cairo_set_line_width(cr, 2.0);
    const auto& pts = s.path->points_G_m;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double x = f.px(pts[i][u]), y = f.py(pts[i][v]);
      i == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    if (s.path->closed) cairo_close_path(cr);
    cairo_stroke(cr);
  }
  setColour(cr, kOrange);
  cairo_set_line_width(cr, 1.0);
  bool pen_down = false;
  for (const ExerciseSampleRecord& r : samples) {
    if (!r.wrist_G_m.allFinite()) {
      pen_down = false;
      continue;
    }
    const double x = f.px(r.wrist_G_m[u]), y = f.py(r.wrist_G_m[v]);
    pen_down ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
    pen_down = true;
  }
  cairo_stroke(cr);
  const double pt_per_m = (f.x1 - f.x0) / span_m;
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const auto& t = s.targets[i];
    setColour(cr, t.touched_t_s ? kGreen : (t.ended_t_s ? kVermillion : kGrey));
    cairo_set_line_width(cr, 1.5);
    const double x = f.px(t.target.position_G_m[u]), y = f.py(t.target.position_G_m[v]);
    const double r_pt = t.target.radius_m * pt_per_m;
    cairo_arc(cr, x, y, r_pt, 0.0, 2.0 * kPi);
    cairo_stroke(cr);
    drawText(cr, std::to_string(i + 1), x, y + 3.0, kTickSizePt, true, 0.5);
  }
  cairo_restore(cr);
}

// ---- reach times -------------------------------------------------------------------------

void drawReachTimes(cairo_t* cr, const ChartSize& size, const ExerciseSummary& s) {
  const ChartLabels labels = chartLabels(ChartId::kReachTimes);
  drawTitle(cr, labels.title);
  drawLegend(cr,
             {{"touched (points above the bar)", kGreen, LegendEntry::kBar},
              {"missed", kVermillion, LegendEntry::kBar},
              {"time limit", kBlack, LegendEntry::kDashed}},
             27.0);
  const double limit_s = s.time_limit_s > 0.0 ? s.time_limit_s : 1.0;
  const int n = std::max<int>(1, static_cast<int>(s.targets.size()));
  const Frame f{kPlotLeftPt, kPlotTopPt, size.width_pt - kPlotRightPt, size.height_pt - kPlotBottomPt,
                0.5, n + 0.5, 0.0, 1.15 * limit_s};
  drawAxes(cr, f, 1.0, niceStep(1.15 * limit_s, 6), labels.x_axis, labels.y_axis);
  const double bar_pt = 0.6 * (f.x1 - f.x0) / n;
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const auto& t = s.targets[i];
    const double x = f.px(static_cast<double>(i + 1));
    if (t.touched_t_s && t.reachTime_s()) {
      setColour(cr, kGreen);
      cairo_rectangle(cr, x - 0.5 * bar_pt, f.py(*t.reachTime_s()), bar_pt, f.y1 - f.py(*t.reachTime_s()));
      cairo_fill(cr);
      setColour(cr, kTextGrey);
      drawText(cr, std::to_string(t.points) + " pts", x, f.py(*t.reachTime_s()) - 3.0, kTickSizePt, false, 0.5);
    } else if (t.ended_t_s) {
      setColour(cr, kVermillion, 0.35);
      cairo_rectangle(cr, x - 0.5 * bar_pt, f.py(limit_s), bar_pt, f.y1 - f.py(limit_s));
      cairo_fill(cr);
      setColour(cr, kVermillion);
      drawText(cr, "missed", x, f.py(limit_s) - 3.0, kTickSizePt, true, 0.5);
    } else {
      setColour(cr, kGrey);
      drawText(cr, t.shown_t_s ? "recording ended" : "not shown", x, f.y1 - 4.0, kTickSizePt, false, 0.5);
    }
  }
  setColour(cr, kBlack);
  cairo_set_line_width(cr, 1.0);
  const double dash[] = {4.0, 2.5};
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_move_to(cr, f.x0, f.py(limit_s));
  cairo_line_to(cr, f.x1, f.py(limit_s));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace

double drawText(cairo_t* cr, const std::string& text, double x, double y, double size_pt, bool bold, double anchor) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - anchor * extents.x_advance, y);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
  return extents.x_advance;
}

ChartLabels chartLabels(ChartId id) {
  constexpr const char* kTime = "time since the exercise began (s)";
  switch (id) {
    case ChartId::kFlexionExtension: return {"Shoulder flexion (+) and extension (−) over time", kTime, "angle (°)"};
    case ChartId::kAbductionAdduction: return {"Shoulder abduction (+) and adduction (−) over time", kTime, "angle (°)"};
    case ChartId::kElbowFlexion: return {"Elbow flexion over time", kTime, "angle (°)"};
    case ChartId::kTopView: return {"Wrist path seen from above (frame G)", "x, to the right (m)", "y, forward (m)"};
    case ChartId::kSideView: return {"Wrist path seen from the side (frame G)", "y, forward (m)", "z, up (m)"};
    case ChartId::kReachTimes: return {"Reach time per target", "target (numbered as in the wrist views)", "reach time (s)"};
    case ChartId::kPathDeviation: return {"Wrist deviation from the path over time", kTime, "deviation (mm)"};
  }
  return {"", "", ""};
}

ChartSize chartSize(ChartId id) {
  switch (id) {
    case ChartId::kTopView:
    case ChartId::kSideView: return {0.5 * (kContentWidthPt - kChartGapPt), 0.5 * (kContentWidthPt - kChartGapPt) + 36.0};
    default: return {kContentWidthPt, 190.0};
  }
}

std::vector<std::vector<ChartId>> chartRows(const ExerciseSummary& s) {
  std::vector<std::vector<ChartId>> rows;
  if (s.config.kind == exercise::ExerciseKind::kReach) rows.push_back({ChartId::kReachTimes});
  if (s.config.kind == exercise::ExerciseKind::kPathFollowing) rows.push_back({ChartId::kPathDeviation});
  rows.push_back({ChartId::kTopView, ChartId::kSideView});
  rows.push_back({ChartId::kFlexionExtension});
  rows.push_back({ChartId::kAbductionAdduction});
  rows.push_back({ChartId::kElbowFlexion});
  // The counted movement's chart first in a range-of-motion session: it is what was exercised.
  if (s.config.kind == exercise::ExerciseKind::kRangeOfMotion) {
    const ChartId counted = s.config.movement == exercise::RomMovement::kShoulderFlexion ? ChartId::kFlexionExtension
                            : s.config.movement == exercise::RomMovement::kShoulderAbduction ? ChartId::kAbductionAdduction
                                                                                             : ChartId::kElbowFlexion;
    const auto it = std::find(rows.begin(), rows.end(), std::vector<ChartId>{counted});
    std::rotate(rows.begin(), it, it + 1);
  }
  return rows;
}

void drawChart(cairo_t* cr, ChartId id, const ExerciseSummary& s, const std::vector<ExerciseSampleRecord>& samples) {
  const ChartSize size = chartSize(id);
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_rectangle(cr, 0.0, 0.0, size.width_pt, size.height_pt);
  cairo_fill(cr);
  switch (id) {
    case ChartId::kTopView:
    case ChartId::kSideView: drawWristView(cr, id == ChartId::kTopView, size, s, samples); break;
    case ChartId::kReachTimes: drawReachTimes(cr, size, s); break;
    default: drawTimeChart(cr, timeChart(id, s, samples), chartLabels(id), size, s, samples); break;
  }
  cairo_restore(cr);
}

double rowHeight_pt(const std::vector<ChartId>& row) {
  double h = 0.0;
  for (const ChartId id : row) h = std::max(h, chartSize(id).height_pt);
  return h;
}

void drawChartRow(cairo_t* cr, const std::vector<ChartId>& row, const ExerciseSummary& s,
                  const std::vector<ExerciseSampleRecord>& samples) {
  cairo_save(cr);
  for (const ChartId id : row) {
    drawChart(cr, id, s, samples);
    cairo_translate(cr, chartSize(id).width_pt + kChartGapPt, 0.0);
  }
  cairo_restore(cr);
}

}  // namespace armtracker::exercise_report
