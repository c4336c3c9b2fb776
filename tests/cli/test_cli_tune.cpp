// armtracker tune: the noises fitted without truth, written as a params file that track reads;
// --check's one line; and the inputs it refuses.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/filter_params_io.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "cli_support.hpp"

namespace armtracker::test {

namespace {

// A simulated 20 s reach with its truth (fixed seed 4).
ArmRecording reachRecording() {
  sim::MotionSpec motion;
  motion.motion = sim::Motion::kReachForward;
  motion.duration_s = 20.0;
  motion.seed = 4;
  return sim::toRecording(sim::simulate(sim::ArmTrajectory(motion), sim::SensorModelParams{}, ArmGeometry{}, 20.0, 4));
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The file without its comment lines (they name the recording).
std::string paramLines(const fs::path& file) {
  std::string out;
  std::istringstream in(fileText(file));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') out += line + "\n";
  }
  return out;
}

struct CheckLine {
  double accel_mean = NAN, mag_mean = NAN;
};
// tune --check's stdout alone (stderr dropped): exactly its first line parsed.
CheckLine check(const fs::path& recording, const fs::path& params, std::string& first_line) {
  const Result r = runCommand("{ " + std::string(ARMTRACKER_EXE) + " tune --check --in " + recording.string() + " --params " +
                              params.string() + " 2>/dev/null; }");
  REQUIRE(r.status == 0);
  first_line = r.output.substr(0, r.output.find('\n'));
  static const std::regex kLine(R"(nis: accel mean ([0-9.e+-]+) \(dof 2\), mag mean ([0-9.e+-]+) \(dof 1\))");
  std::smatch m;
  if (!std::regex_match(first_line, m, kLine)) return {};
  return {std::stod(m[1].str()), std::stod(m[2].str())};
}

}  // namespace

TEST_CASE("cli: tune fits the noises without the truth, writes what track --params reads, and --check prints its one line") {
  TempDir dir;
  const ArmRecording recording = reachRecording();
  const fs::path rec = dir / "rec.csv";
  io::writeArmRecording(rec, recording);
  ArmRecording without_truth = recording;
  without_truth.truth.clear();
  const fs::path rec_no_truth = dir / "rec-no-truth.csv";
  io::writeArmRecording(rec_no_truth, without_truth);
  // A start far from what the data asks for, and a gate tune does not touch.
  const fs::path start = dir.write("start.txt", "robust.accel_direction_noise = 0.5\nrobust.mag_heading_noise_rad = 1.5\nrobust.mag_nis_gate = 20\n");

  const fs::path tuned = dir / "tuned.txt";
  const Result r = run("tune --in " + rec.string() + " --params " + start.string() + " --out " + tuned.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  // Before -> after per noise, by the sliders' labels.
  CHECK(r.output.find("accel direction noise [rad] 0.5 -> ") != std::string::npos);
  CHECK(r.output.find("mag heading noise [rad] 1.5 -> ") != std::string::npos);
  CHECK(r.output.find("gyro noise (process) [rad/sqrt(s)] ") != std::string::npos);
  CHECK(r.output.find("truth (information only, not used by the fit): upper-arm orientation RMSE ") != std::string::npos);
  CHECK(r.output.find("\x1b") == std::string::npos);  // no progress line: stderr is no terminal here
  FilterConfig start_config, tuned_config;
  io::loadFilterParams(start, start_config);
  io::loadFilterParams(tuned, tuned_config);
  CHECK(tuned_config.robust.accel_direction_noise != start_config.robust.accel_direction_noise);
  CHECK(tuned_config.robust.mag_heading_noise_rad != start_config.robust.mag_heading_noise_rad);
  CHECK(tuned_config.robust.mag_nis_gate == 20.0);  // the start's other fields kept
  CHECK(tuned_config.paper.unscented.alpha == start_config.paper.unscented.alpha);
  CHECK(std::distance(fs::directory_iterator(dir / ""), fs::directory_iterator{}) == 4);  // no temporary left

  // The truth is not used: the same recording without it gives the same params.
  const fs::path tuned_no_truth = dir / "tuned-no-truth.txt";
  const Result blind = run("tune --in " + rec_no_truth.string() + " --params " + start.string() + " --out " + tuned_no_truth.string());
  INFO(blind.output);
  REQUIRE(blind.status == 0);
  CHECK(blind.output.find("information only") == std::string::npos);  // no RMSE line without truth
  CHECK(paramLines(tuned_no_truth) == paramLines(tuned));

  // track reads it.
  const Result tracked = run("track --in " + rec.string() + " --params " + tuned.string() + " --out " + (dir / "arm.csv").string());
  INFO(tracked.output);
  CHECK(tracked.status == 0);

  // --check: exactly the one line on stdout first, and the fit brought both means toward dof.
  std::string line_before, line_after;
  const CheckLine before = check(rec, start, line_before);
  const CheckLine after = check(rec, tuned, line_after);
  INFO(line_before);
  INFO(line_after);
  REQUIRE(std::isfinite(before.accel_mean));
  REQUIRE(std::isfinite(after.accel_mean));
  CHECK(std::abs(std::log(after.accel_mean / 2.0)) < std::abs(std::log(before.accel_mean / 2.0)));
  CHECK(std::abs(std::log(after.mag_mean / 1.0)) < std::abs(std::log(before.mag_mean / 1.0)));
  // The fit's own report gives the same window statistic as --check of its result.
  const std::size_t mag_at = line_after.find(", mag mean ");
  CHECK(r.output.find(" -> " + line_after.substr(16, mag_at - 16)) != std::string::npos);  // "X (dof 2)" after "nis: accel mean "
  CHECK(r.output.find(" -> " + line_after.substr(mag_at + 11)) != std::string::npos);
}

TEST_CASE("cli: tune refuses a missing or bad --in or --params with exit 2 naming it, and leaves --out as it was") {
  TempDir dir;
  const fs::path rec = dir / "rec.csv";
  io::writeArmRecording(rec, reachRecording());
  const fs::path out = dir.write("out.txt", "robust.mag_nis_gate = 7\n");
  const fs::path bad_csv = dir.write("bad.csv", "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n0,0,0,0,0,0,9.8,20,0,abc\n");
  const fs::path bad_params = dir.write("bad.txt", "# start\nrobust.accel_direction_noise = 0.02\nrobust.bogus = 1\n");
  const fs::path out_of_range = dir.write("range.txt", "robust.accel_direction_noise = -1\n");
  struct Bad {
    std::string arguments, named;
  };
  for (const Bad& bad : {
           Bad{"--in " + (dir / "missing.csv").string() + " --out " + out.string(), (dir / "missing.csv").string() + ": cannot open"},
           Bad{"--in " + bad_csv.string() + " --out " + out.string(), bad_csv.string() + ":2:"},
           Bad{"--in " + rec.string() + " --params " + bad_params.string() + " --out " + out.string(),
               bad_params.string() + ":3: unknown parameter 'robust.bogus'"},
           Bad{"--in " + rec.string() + " --params " + out_of_range.string() + " --out " + out.string(), "accel_direction_noise"},
           Bad{"--in " + rec.string() + " --params " + (dir / "none.txt").string() + " --out " + out.string(),
               (dir / "none.txt").string()},
           Bad{"--in " + rec.string() + " --params " + bad_params.string() + " --check", "robust.bogus"},
           Bad{"--in " + rec.string(), "give --out PARAMS.txt (fit) or --check (no fit)"},
           Bad{"--in " + rec.string() + " --check --out " + out.string(), "one of them"},
           Bad{"--out " + out.string(), "--in"},
       }) {
    const Result r = run("tune " + bad.arguments);
    INFO(bad.arguments << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(bad.named) != std::string::npos);
  }
  CHECK(fileText(out) == "robust.mag_nis_gate = 7\n");
}

}  // namespace armtracker::test
