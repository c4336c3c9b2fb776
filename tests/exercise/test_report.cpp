#include <doctest/doctest.h>
#include <stb/stb_image.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "armtracker/exercise_report/report.hpp"
#include "armtracker/io/csv_table.hpp"
#include "cli/cli_support.hpp"
#include "exercise/sim_support.hpp"

namespace ex = armtracker::exercise;
namespace rep = armtracker::exercise_report;
using armtracker::test::TempDir;

namespace {

nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

// Pixels of one colour inside a rectangle of an RGBA image.
int countColour(const unsigned char* rgba, int width, int x0, int y0, int x1, int y1, int r, int g, int b) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = rgba + (static_cast<std::size_t>(y) * width + x) * 4;
      n += (p[0] == r && p[1] == g && p[2] == b) ? 1 : 0;
    }
  }
  return n;
}

// Only the wrist matters to reach and path; the upper arm stays in the T-pose (identity).
ex::ExerciseInput wristAt(double t, const Eigen::Vector3d& wrist) {
  ex::ExerciseInput in;
  in.t_s = t;
  in.wrist_G_m = wrist;
  return in;
}

}  // namespace

TEST_CASE("report: a range-of-motion session's JSON, CSV and PNG re-read") {
  const auto run = armtracker::test::simulateMotion(armtracker::sim::Motion::kShoulderAbduction, 12.0, 3);
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kRangeOfMotion;
  config.movement = ex::RomMovement::kShoulderAbduction;
  config.level = 2;
  const ex::ExerciseSession session = armtracker::test::runTracked(run.recording, config);
  const ex::ExerciseSummary summary = session.summary();
  TempDir dir;
  rep::writeReport(dir / "report", session);

  const nlohmann::json j = readJson(dir / "report" / "summary.json");
  CHECK(j["exercise"] == "rom");
  CHECK(j["level"] == 2);
  CHECK(j["samples"] == summary.samples);
  CHECK(j["repetitions"] == summary.repetitions);
  CHECK(j["score"] == summary.score);
  CHECK(j["range_of_motion"]["movement"] == "shoulder_abduction");
  CHECK(j["range_of_motion"]["shoulder_abduction"]["max_deg"].get<double>() == doctest::Approx(summary.rom.abduction_max_deg));
  CHECK(j["range_of_motion"]["shoulder_abduction"]["normal_deg"] == 180.0);
  CHECK(j["range_of_motion"]["shoulder_adduction"]["normal_deg"].is_null());
  CHECK(j["range_of_motion"]["elbow_flexion"]["normal_deg"] == 150.0);
  CHECK_FALSE(j.contains("reach"));
  CHECK_FALSE(j.contains("path"));

  std::vector<std::string_view> columns(rep::kSampleColumns.begin(), rep::kSampleColumns.end());
  const armtracker::io::CsvColumns csv = armtracker::io::readCsvColumns(dir / "report" / "samples.csv", columns);
  REQUIRE(csv.rows() == session.samples().size());
  const auto& samples = session.samples();
  const std::size_t k = samples.size() / 2;
  CHECK((*csv.find("t"))[k] == doctest::Approx(samples[k].t_s).epsilon(1e-9));
  CHECK((*csv.find("abduction_adduction_deg"))[k] == doctest::Approx(samples[k].abduction_adduction_deg).epsilon(1e-8));
  CHECK((*csv.find("wrist_z"))[k] == doctest::Approx(samples[k].wrist_G_m.z()).epsilon(1e-8));
  CHECK(std::isnan((*csv.find("deviation_m"))[k]));  // rom has no deviation
  CHECK((*csv.find("repetitions")).back() == summary.repetitions);

  int w = 0, h = 0, channels = 0;
  unsigned char* png = stbi_load((dir / "report" / "plot.png").c_str(), &w, &h, &channels, 4);
  REQUIRE(png != nullptr);
  CHECK(w == rep::kPlotWidth);
  CHECK(h == rep::kPlotHeight);
  // The wrist trace (orange) is drawn in the views; the abduction curve (green) in the angles.
  CHECK(countColour(png, w, 10, 10, 390, 790, 255, 150, 40) > 200);
  CHECK(countColour(png, w, 410, 10, 1190, 560, 80, 210, 100) > 500);
  stbi_image_free(png);
}

TEST_CASE("report: reach targets and path statistics in the JSON, an unwritable directory is an error") {
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kReach;
  ex::ExerciseSession reach(config);
  for (int i = 0; i < 300; ++i) reach.update(wristAt(i * 0.01, Eigen::Vector3d(0, 0, -0.55)));
  TempDir dir;
  rep::writeReport(dir / "reach", reach);
  const nlohmann::json j = readJson(dir / "reach" / "summary.json");
  REQUIRE(j["reach"]["targets"].size() == 8);
  CHECK(j["reach"]["touched"] == 0);
  CHECK(j["reach"]["missed"] == 0);  // 3 s < the 10 s limit: the first is still up
  CHECK(j["reach"]["targets"][0]["shown_s"] == 0.0);
  CHECK(j["reach"]["targets"][0]["touched_s"].is_null());
  CHECK(j["reach"]["targets"][1]["shown_s"].is_null());
  CHECK(j["reach"]["targets"][0]["x_m"].get<double>() == doctest::Approx(reach.summary().targets[0].target.position_G_m.x()));

  config.kind = ex::ExerciseKind::kPathFollowing;
  ex::ExerciseSession path(config);
  const ex::ExercisePath shape = path.summary().path.value();
  for (std::size_t i = 0; i < shape.points_G_m.size(); ++i) {
    path.update(wristAt(static_cast<double>(i) * 0.01, shape.points_G_m[i] + Eigen::Vector3d(0, 0, 0.01)));
  }
  rep::writeReport(dir / "path", path);
  const nlohmann::json p = readJson(dir / "path" / "summary.json");
  CHECK(p["path"]["shape"] == "circle");
  CHECK(p["path"]["rms_deviation_m"].get<double>() == doctest::Approx(0.01).epsilon(1e-6));
  CHECK(p["path"]["length_m"].get<double>() == doctest::Approx(shape.length_m));

  // A report directory below a regular file cannot be created.
  const auto file = dir.write("plain.txt", "x");
  CHECK_THROWS_AS(rep::writeReport(file / "sub", path), rep::ReportError);
  // /dev/full accepts the open and fails the write (ENOSPC).
  if (std::filesystem::exists("/dev/full")) {
    CHECK_THROWS_AS(rep::writeSamplesCsv("/dev/full", path.samples()), rep::ReportError);
  }
}
