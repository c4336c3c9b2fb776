#include "armtracker/exercise_report/report.hpp"

#include <ctime>

namespace armtracker::exercise_report {

std::string localDateTimeNow(const char* strftime_format) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[64];
  std::strftime(buf, sizeof buf, strftime_format, &local);
  return buf;
}

void writeReport(const std::filesystem::path& dir, const exercise::ExerciseSession& session, const ReportInfo& info) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw ReportError(dir.string() + ": cannot create the report directory (" +
                      (ec ? ec.message() : std::string("exists and is not a directory")) + ")");
  }
  const exercise::ExerciseSummary summary = session.summary();
  writeSummaryJson(dir / "summary.json", summary, info);
  writeSamplesCsv(dir / "samples.csv", session.samples());
  writePlotPng(dir / "plot.png", summary, session.samples());
  writeReportHtml(dir / "report.html", summary, session.samples(), info);
  writeReportPdf(dir / "report.pdf", summary, session.samples(), info);
}

}  // namespace armtracker::exercise_report
