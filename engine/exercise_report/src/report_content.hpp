#pragma once
// What report.html and report.pdf say besides their charts, built once from the summary: the
// title, the facts of the session (patient, date, side, exercise, level, ...), the results
// table and the notes under it. Each writer only lays these strings out.
#include <string>
#include <utility>
#include <vector>

#include "armtracker/exercise/session.hpp"
#include "armtracker/exercise_report/report.hpp"

namespace armtracker::exercise_report {

struct ResultRow {
  std::string measure;  // "Shoulder flexion, maximum"
  std::string result;   // "123.4°"
  std::string normal;   // "180°", "of 800 points", or "—" where no normal value is agreed
  std::string note;     // "69 % of normal"
  bool emphasised = false;  // the score: set in bold
};

struct ReportContent {
  std::string title;
  std::vector<std::pair<std::string, std::string>> facts;  // label, value
  std::vector<std::string> columns;                        // the results table's header
  std::vector<ResultRow> rows;
  std::vector<std::string> notes;
};

ReportContent reportContent(const exercise::ExerciseSummary& summary, const ReportInfo& info);

}  // namespace armtracker::exercise_report
