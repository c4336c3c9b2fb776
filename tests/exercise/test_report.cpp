#include <doctest/doctest.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// Pixels within 40 per channel of one colour in the rows [y0, y1) of an RGBA image (the
// charts' lines are anti-aliased, so their pixels are near the colour, not equal to it).
int countNear(const unsigned char* rgba, int width, int y0, int y1, int r, int g, int b) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = rgba + (static_cast<std::size_t>(y) * width + x) * 4;
      n += (std::abs(p[0] - r) < 40 && std::abs(p[1] - g) < 40 && std::abs(p[2] - b) < 40) ? 1 : 0;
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
  rep::writeReport(dir / "report", session, {"P-0042", "", "2024-05-02 14:30", "abd.csv"});

  const nlohmann::json j = readJson(dir / "report" / "summary.json");
  CHECK(j["exercise"] == "rom");
  CHECK(j["level"] == 2);
  CHECK(j["samples"] == summary.samples);
  CHECK(j["repetitions"] == summary.repetitions);
  CHECK(j["score"] == summary.score);
  // rom scores the counted movement's maximum in percent of its normal range.
  CHECK(j["score_max"] == ex::kRomMaxScore);
  CHECK(j["score"].get<int>() <= j["score_max"].get<int>());
  CHECK(j["patient"]["id"] == "P-0042");
  CHECK(j["patient"]["name"].is_null());
  CHECK(j["date"] == "2024-05-02 14:30");
  CHECK(j["units"]["_deg"] == "degree");
  CHECK(j["units"]["_m"] == "m");
  CHECK(j["units"]["_s"] == "s");
  CHECK(j["units"]["score_max"] == "points");
  CHECK(j["frames"]["positions"] == "G");
  CHECK(j["frames"]["G"].get<std::string>().find("T-pose") != std::string::npos);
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
  // 2 px per pt, A4's text width: about 1000 px; five rows of charts: taller than wide.
  CHECK(w > 900);
  CHECK(h > w);
  // The counted movement's chart comes first (top quarter): its abduction curve, Okabe-Ito
  // green; the wrist trace (orange) is in the views below it.
  CHECK(countNear(png, w, 0, h / 4, 0, 158, 115) > 500);
  CHECK(countNear(png, w, h / 4, h / 2, 230, 159, 0) > 200);
  stbi_image_free(png);
}

TEST_CASE("report: reach targets and path statistics in the JSON, an unwritable directory is an error") {
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kReach;
  ex::ExerciseSession reach(config);
  for (int i = 0; i < 300; ++i) reach.update(wristAt(i * 0.01, Eigen::Vector3d(0, 0, -0.55)));
  TempDir dir;
  rep::writeReport(dir / "reach", reach, {"", "Anna", "", ""});
  const nlohmann::json j = readJson(dir / "reach" / "summary.json");
  REQUIRE(j["reach"]["targets"].size() == 8);
  CHECK(j["score_max"] == 8 * ex::kReachTargetMaxPoints);
  CHECK(j["reach"]["frame"] == "G");
  CHECK(j["reach"]["time_limit_s"] == 10.0);
  CHECK(j["patient"]["id"].is_null());
  CHECK(j["patient"]["name"] == "Anna");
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
  rep::writeReport(dir / "path", path, {});
  const nlohmann::json p = readJson(dir / "path" / "summary.json");
  CHECK(p["score_max"] == ex::kPathMaxScore);
  // Every sample 10 mm off the path, within the level's 60 mm tolerance: the full score.
  CHECK(p["score"] == p["score_max"]);
  CHECK(p["path"]["shape"] == "circle");
  CHECK(p["path"]["rms_deviation_m"].get<double>() == doctest::Approx(0.01).epsilon(1e-6));
  CHECK(p["path"]["length_m"].get<double>() == doctest::Approx(shape.length_m));

  // A report directory below a regular file cannot be created.
  const auto file = dir.write("plain.txt", "x");
  CHECK_THROWS_AS(rep::writeReport(file / "sub", path, {}), rep::ReportError);
  // /dev/full accepts the open and fails the write (ENOSPC).
  if (std::filesystem::exists("/dev/full")) {
    CHECK_THROWS_AS(rep::writeSamplesCsv("/dev/full", path.samples()), rep::ReportError);
  }
}

TEST_CASE("report: the score maximum is reached by a wrist that is inside every target as it appears") {
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kReach;
  ex::ExerciseSession session(config);
  const std::vector<ex::ReachTargetResult> targets = session.summary().targets;
  // 100 Hz, the wrist at the target on show from the sample it appears at: each reach time
  // is 0 or one sample, under 1 % of the 10 s limit.
  for (double t = 0.0; !session.finished() && t < 10.0; t += 0.01) {
    const std::vector<ex::ReachTargetResult> now = session.summary().targets;
    const auto shown = std::find_if(now.begin(), now.end(), [](const auto& r) { return r.shown_t_s && !r.ended_t_s; });
    session.update(wristAt(t, shown != now.end() ? shown->target.position_G_m : targets.front().target.position_G_m));
  }
  const ex::ExerciseSummary s = session.summary();
  CHECK(session.finished());
  CHECK(s.repetitions == 8);
  CHECK(s.score_max == 8 * ex::kReachTargetMaxPoints);
  CHECK(s.score == s.score_max);
}
