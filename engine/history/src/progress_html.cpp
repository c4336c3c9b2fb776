#include "armtracker/history/progress_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <system_error>

namespace armtracker::history {
namespace {

struct Series {
  std::string name;
  const char* colour;
  std::vector<std::optional<double>> values;  // one per session; empty = gap
};

struct Chart {
  std::string title;
  std::string y_axis;  // quantity and unit
  std::vector<Series> series;
};

constexpr double kWidth = 760.0;
constexpr double kHeight = 300.0;
constexpr double kLeft = 70.0;    // room for the y tick labels and the axis title
constexpr double kRight = 20.0;
constexpr double kTop = 56.0;     // title and legend
constexpr double kBottom = 50.0;  // date labels and the axis title
// Colour-blind-safe (Okabe & Ito 2008).
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7"};

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// A round tick step (1, 2 or 5 times a power of ten) giving about five ticks up to top.
double tickStep(double top) {
  const double raw = top / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string svgLineChart(const Chart& chart, const std::vector<std::string>& dates) {
  const std::size_t n = dates.size();
  double top = 0.0;
  for (const Series& s : chart.series) {
    for (const auto& v : s.values) {
      if (v) top = std::max(top, *v);
    }
  }
  const double step = tickStep(top > 0.0 ? top : 1.0);
  const double y_max = std::ceil((top > 0.0 ? top : 1.0) / step) * step;
  const double plot_w = kWidth - kLeft - kRight;
  const double plot_h = kHeight - kTop - kBottom;
  const auto x = [&](std::size_t i) { return kLeft + (n > 1 ? plot_w * static_cast<double>(i) / static_cast<double>(n - 1) : plot_w / 2); };
  const auto y = [&](double v) { return kTop + plot_h * (1.0 - v / y_max); };

  std::string svg = "<svg role=\"img\" width=\"" + number(kWidth) + "\" height=\"" + number(kHeight) + "\" viewBox=\"0 0 " +
                    number(kWidth) + " " + number(kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<title>" + escaped(chart.title) + "</title>\n";
  svg += "<text x=\"" + number(kWidth / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" +
         escaped(chart.title) + "</text>\n";
  // Legend: one swatch and name per series, in a row under the title.
  double legend_x = kLeft;
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const Series& s = chart.series[k];
    svg += "<line x1=\"" + number(legend_x) + "\" y1=\"36\" x2=\"" + number(legend_x + 20) + "\" y2=\"36\" stroke=\"" +
           s.colour + "\" stroke-width=\"3\"/><text x=\"" + number(legend_x + 26) + "\" y=\"40\">" + escaped(s.name) +
           "</text>\n";
    legend_x += 40.0 + 7.0 * static_cast<double>(s.name.size());
  }
  // Axes, y ticks with grid lines, the axis titles.
  svg += "<g stroke=\"#444\"><line x1=\"" + number(kLeft) + "\" y1=\"" + number(kTop) + "\" x2=\"" + number(kLeft) + "\" y2=\"" +
         number(kTop + plot_h) + "\"/><line x1=\"" + number(kLeft) + "\" y1=\"" + number(kTop + plot_h) + "\" x2=\"" +
         number(kLeft + plot_w) + "\" y2=\"" + number(kTop + plot_h) + "\"/></g>\n";
  for (double v = 0.0; v <= y_max + step / 2; v += step) {
    svg += "<line x1=\"" + number(kLeft) + "\" y1=\"" + number(y(v)) + "\" x2=\"" + number(kLeft + plot_w) + "\" y2=\"" +
           number(y(v)) + "\" stroke=\"#ddd\"/><text x=\"" + number(kLeft - 6) + "\" y=\"" + number(y(v) + 4) +
           "\" text-anchor=\"end\">" + number(v) + "</text>\n";
  }
  svg += "<text transform=\"translate(16 " + number(kTop + plot_h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         escaped(chart.y_axis) + "</text>\n";
  // At most about eight date labels, so they do not overlap.
  const std::size_t every = std::max<std::size_t>(1, (n + 7) / 8);
  for (std::size_t i = 0; i < n; i += every) {
    // The newest date ends at the plot's right edge instead of running past the chart.
    const char* anchor = n > 1 && i == n - 1 ? "end" : "middle";
    svg += "<text x=\"" + number(x(i)) + "\" y=\"" + number(kTop + plot_h + 16) + "\" text-anchor=\"" + anchor + "\">" +
           escaped(dates[i]) + "</text>\n";
  }
  svg += "<text x=\"" + number(kLeft + plot_w / 2) + "\" y=\"" + number(kHeight - 8) +
         "\" text-anchor=\"middle\">session (date, oldest to newest)</text>\n";
  // The lines, broken where a session has no value, with a dot on every value so that a lone
  // one shows.
  for (const Series& s : chart.series) {
    std::string points;
    const auto flush = [&] {
      if (!points.empty()) svg += "<polyline fill=\"none\" stroke=\"" + std::string(s.colour) + "\" stroke-width=\"2\" points=\"" + points + "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.values[i]) {
        flush();
        continue;
      }
      if (!points.empty()) points += ' ';
      points += number(x(i));
      points += ',';
      points += number(y(*s.values[i]));
      svg += "<circle cx=\"" + number(x(i)) + "\" cy=\"" + number(y(*s.values[i])) + "\" r=\"3\" fill=\"" + s.colour +
             "\"><title>" + escaped(s.name) + ": " + number(*s.values[i]) + "</title></circle>\n";
    }
    flush();
  }
  if (top <= 0.0) {
    svg += "<text x=\"" + number(kLeft + plot_w / 2) + "\" y=\"" + number(kTop + plot_h / 2) +
           "\" text-anchor=\"middle\" fill=\"#888\">no sessions with these values</text>\n";
  }
  return svg + "</svg>\n";
}

template <class Value>
Series series(std::string name, std::size_t k, const std::vector<SessionRecord>& sessions, Value value) {
  Series s{std::move(name), kColours[k % std::size(kColours)], {}};
  for (const SessionRecord& r : sessions) s.values.push_back(value(r));
  return s;
}

std::optional<double> detail(const SessionRecord& r, double SessionDetails::*field) {
  return r.details ? std::optional<double>((*r.details).*field) : std::nullopt;
}

}  // namespace

std::string progressHtml(const std::string& patient, const std::vector<SessionRecord>& sessions) {
  std::vector<std::string> dates;
  for (const SessionRecord& r : sessions) dates.push_back(r.started_at.substr(0, 10));
  const auto reach = [](const SessionRecord& r) { return r.details ? reachTimes(*r.details) : std::nullopt; };
  const Chart charts[] = {
      {"Range of motion maxima", "angle (deg)",
       {series("shoulder flexion", 0, sessions, [](const SessionRecord& r) { return detail(r, &SessionDetails::flexion_max_deg); }),
        series("shoulder extension", 1, sessions, [](const SessionRecord& r) { return detail(r, &SessionDetails::extension_max_deg); }),
        series("shoulder abduction", 2, sessions, [](const SessionRecord& r) { return detail(r, &SessionDetails::abduction_max_deg); }),
        series("elbow flexion", 3, sessions, [](const SessionRecord& r) { return detail(r, &SessionDetails::elbow_flexion_max_deg); })}},
      {"Reach times", "reach time (s)",
       {series("mean reach time", 0, sessions, [&](const SessionRecord& r) {
          const auto t = reach(r);
          return t ? std::optional<double>(t->mean_s) : std::nullopt;
        }),
        series("slowest reach time", 1, sessions, [&](const SessionRecord& r) {
          const auto t = reach(r);
          return t ? std::optional<double>(t->slowest_s) : std::nullopt;
        })}},
      {"Scores", "score (points)",
       {series("reach", 0, sessions, [](const SessionRecord& r) {
          return r.kind == exercise::ExerciseKind::kReach ? std::optional<double>(r.score) : std::nullopt;
        }),
        series("rom", 1, sessions, [](const SessionRecord& r) {
          return r.kind == exercise::ExerciseKind::kRangeOfMotion ? std::optional<double>(r.score) : std::nullopt;
        }),
        series("path", 2, sessions, [](const SessionRecord& r) {
          return r.kind == exercise::ExerciseKind::kPathFollowing ? std::optional<double>(r.score) : std::nullopt;
        })}},
  };
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>armtracker progress: patient " +
                     escaped(patient) + "</title>\n</head>\n<body style=\"font-family: sans-serif\">\n<h1>Progress of patient " +
                     escaped(patient) + "</h1>\n<p>" + std::to_string(sessions.size()) + " sessions";
  if (!sessions.empty()) html += ", " + escaped(sessions.front().started_at) + " to " + escaped(sessions.back().started_at);
  html += ".</p>\n";
  for (const Chart& chart : charts) html += "<figure>\n" + svgLineChart(chart, dates) + "</figure>\n";
  html += "<h2>Sessions</h2>\n<pre style=\"white-space: pre-wrap\">\n";  // wraps on a narrow page
  for (const SessionRecord& r : sessions) html += escaped(sessionLine(r)) + "\n";
  return html + "</pre>\n</body>\n</html>\n";
}

void writeProgressHtml(const std::filesystem::path& file, const std::string& patient,
                       const std::vector<SessionRecord>& sessions) {
  std::filesystem::path partial = file;
  partial += ".tmp";
  {
    std::ofstream out(partial, std::ios::binary);
    out << progressHtml(patient, sessions);
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw HistoryError(file.string() + ": cannot write the progress page, expected a writable directory");
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) throw HistoryError(file.string() + ": cannot write the progress page (" + ec.message() + ")");
}

}  // namespace armtracker::history
