#pragma once
// The report of an exercise session (tracker/exercise/session.hpp), five files:
//   report.html   what a clinician reads: one self-contained file (inline SVG charts, inline
//                 style sheet with a print style for A4, nothing fetched): the patient, date,
//                 side, exercise and level, the results table (maxima against the normal
//                 ranges, repetitions, score out of its maximum) and the charts.
//   report.pdf    the same header, table and charts on A4 pages.
//   summary.json  the ExerciseSummary: config, patient, repetitions, score and score_max,
//                 range of motion beside the normal ranges, reach targets with their times,
//                 path deviation statistics; "units" maps each name's unit suffix to its unit
//                 and "frames" names the frame of every position (G). Non-finite numbers (a
//                 time never reached) are null.
//   samples.csv   one row per logged sample, columns kSampleColumns (degrees, metres, G).
//   plot.png      the report's charts on one image.
// Every chart is drawn once, by the chart module (src/charts.hpp) onto a cairo surface: cairo's
// SVG surface gives the charts inlined in the HTML, its PDF surface the PDF and its image
// surface plot.png. Text is DejaVu Sans (fonts-dejavu-core). Each writer throws ReportError
// naming the file when it cannot be written.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/exercise/session.hpp"

namespace armtracker::exercise_report {

struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline const std::vector<std::string> kSampleColumns = {
    "t",         "plane_of_elevation_deg", "elevation_deg", "axial_rotation_deg", "elbow_flexion_deg",
    "flexion_extension_deg", "abduction_adduction_deg", "wrist_x", "wrist_y", "wrist_z",
    "deviation_m", "repetitions", "score"};

// Who and when, as the report states it; the exercise itself comes from the session.
struct ReportInfo {
  std::string patient_id;    // `--patient ID`; empty = not given (the report says so)
  std::string patient_name;  // `--patient-name NAME`; empty = not given
  std::string date;          // the session's date and time as printed ("2024-05-02 14:30")
  std::string source;        // the recording scored, or "live session"
};

// Local time now in a strftime format; by default "YYYY-MM-DD HH:MM", for ReportInfo::date.
std::string localDateTimeNow(const char* strftime_format = "%Y-%m-%d %H:%M");

void writeSummaryJson(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                      const ReportInfo& info);
void writeSamplesCsv(const std::filesystem::path& file, const std::vector<exercise::ExerciseSampleRecord>& samples);
void writePlotPng(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                  const std::vector<exercise::ExerciseSampleRecord>& samples);
void writeReportHtml(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                     const std::vector<exercise::ExerciseSampleRecord>& samples, const ReportInfo& info);
void writeReportPdf(const std::filesystem::path& file, const exercise::ExerciseSummary& summary,
                    const std::vector<exercise::ExerciseSampleRecord>& samples, const ReportInfo& info);

// All five into dir (created if missing): report.html, report.pdf, summary.json, samples.csv,
// plot.png.
void writeReport(const std::filesystem::path& dir, const exercise::ExerciseSession& session, const ReportInfo& info);

}  // namespace armtracker::exercise_report
