#pragma once
// progress.html: a patient's trends across sessions as one self-contained HTML page (no
// script, no style sheet or font fetched, no external URL), three inline-SVG line charts over
// the sessions in order (x: session number, labelled with its date):
//   "Range of motion maxima" (deg): shoulder flexion, extension, abduction, elbow flexion;
//   "Reach times" (s): mean and slowest per reach session;
//   "Scores" (points): one line per exercise.
// A session without the value (another exercise, or recorded by schema version 1) leaves a gap.
// Then the sessions as `armtracker history` lists them. The chart drawing is all in
// progress_html.cpp, so that it can move onto a shared chart module as one piece.
#include <filesystem>
#include <string>
#include <vector>

#include "armtracker/history/history.hpp"

namespace armtracker::history {

// sessions oldest first. Written to FILE.tmp and renamed, so a failure leaves no half page;
// throws HistoryError naming the file.
void writeProgressHtml(const std::filesystem::path& file, const std::string& patient,
                       const std::vector<SessionRecord>& sessions);
std::string progressHtml(const std::string& patient, const std::vector<SessionRecord>& sessions);

}  // namespace armtracker::history
