// The armtracker executable end to end: exit codes, the messages a user sees, and the
// files it writes. Runs the real binary in a shell, on files made in a temporary folder.
#include <doctest/doctest.h>

#include "cli_support.hpp"

#include "armtracker/conventions.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using armtracker::test::Result;
using armtracker::test::run;
using armtracker::test::TempDir;

namespace {

const char* const kHeader = "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n";

std::string staticRows(int count) {
  std::ostringstream rows;
  for (int i = 0; i < count; ++i) rows << i * 0.01 << ",0.001,-0.002,0.0005,0.1,0.2,9.8,0,25,-43\n";
  return rows.str();
}

}  // namespace

TEST_CASE("cli: --help lists the subcommands, and each subcommand has its own --help") {
  const Result overview = run("--help");
  CHECK(overview.status == 0);
  CHECK(overview.output.find("estimate") != std::string::npos);
  CHECK(overview.output.find("bench") != std::string::npos);
  const Result estimate_help = run("estimate --help");
  CHECK(estimate_help.status == 0);
  CHECK(estimate_help.output.find("--imu IN.csv") != std::string::npos);
  CHECK(estimate_help.output.find("--filter NAME") != std::string::npos);
  const Result unknown = run("frobnicate");
  CHECK(unknown.status == 2);
  CHECK(unknown.output.find("unknown command 'frobnicate'") != std::string::npos);
  // Every command whose usage says "[track's options]" lists all of them, not only the filter's.
  for (const char* command : {"track", "evaluate", "view", "screenshot", "exercise", "export"}) {
    CAPTURE(command);
    const Result help = run(std::string(command) + " --help");
    CHECK(help.status == 0);
    for (const char* option : {"--upper-arm M", "--forearm M", "--side right|left", "--init tpose|accmag",
                               "--lever-arm on|off", "--filter NAME", "--params FILE"}) {
      CAPTURE(option);
      CHECK(help.output.find(option) != std::string::npos);
    }
  }
}

TEST_CASE("cli: estimate writes one quaternion row per input sample") {
  TempDir dir;
  const fs::path in = dir.write("in.csv", std::string("# a comment\n") + kHeader + staticRows(300));
  for (const char* filter : {"robust", "paper", "madgwick"}) {
    const fs::path out = dir / (std::string("out_") + filter + ".csv");
    const Result r = run("estimate --imu " + in.string() + " --out " + out.string() + " --filter " + filter);
    INFO(r.output);
    REQUIRE(r.status == 0);
    std::ifstream file(out);
    std::string line;
    std::getline(file, line);
    CHECK(line == "t,q_w,q_x,q_y,q_z");
    int rows = 0;
    while (std::getline(file, line)) {
      if (!line.empty()) ++rows;
      CHECK(line.find("nan") == std::string::npos);
    }
    CHECK(rows == 300);
  }
}

TEST_CASE("cli: a bad CSV stops with exit status 2 and names the file, line and column") {
  TempDir dir;
  struct Case {
    const char* name;
    std::string text;
    const char* expected;
  };
  const Case cases[] = {
      {"missing_column.csv", "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y\n0,0,0,0,0,0,9.8,0,25\n", "mag_z"},
      {"bad_number.csv", std::string(kHeader) + staticRows(3) + "0.03,0.1,abc,0,0,0,9.8,0,25,-43\n", ":5:3"},
      {"short_line.csv", std::string(kHeader) + staticRows(2) + "0.02,0.1,0.2\n", ":4"},
  };
  for (const Case& c : cases) {
    const fs::path in = dir.write(c.name, c.text);
    const Result r = run("estimate --imu " + in.string() + " --out " + (dir / "out.csv").string());
    INFO(c.name << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(c.name) != std::string::npos);
    CHECK(r.output.find(c.expected) != std::string::npos);
  }
  const Result missing = run("estimate --imu " + (dir / "nope.csv").string() + " --out " + (dir / "out.csv").string());
  CHECK(missing.status == 2);
  CHECK(missing.output.find("nope.csv") != std::string::npos);
}

TEST_CASE("cli: usage mistakes exit 2 with the reason, naming the option, and where the options are listed") {
  TempDir dir;
  const fs::path in = dir.write("in.csv", std::string(kHeader) + staticRows(5));
  const Result no_out = run("estimate --imu " + in.string());
  CHECK(no_out.status == 2);
  CHECK(no_out.output.find("armtracker estimate: --out is required") != std::string::npos);
  CHECK(no_out.output.find("'armtracker estimate --help' lists its options") != std::string::npos);
  const Result no_value = run("estimate --imu " + in.string() + " --out");
  CHECK(no_value.status == 2);
  CHECK(no_value.output.find("--out") != std::string::npos);
  const Result stray = run("estimate --imu " + in.string() + " --out x.csv --frobnicate 3");
  CHECK(stray.status == 2);
  CHECK(stray.output.find("--frobnicate") != std::string::npos);
  const Result not_number = run("track --in x.csv --out y.csv --upper-arm long");
  CHECK(not_number.status == 2);
  CHECK(not_number.output.find("--upper-arm: 'long' is not a number") != std::string::npos);
  const Result bad_filter = run("estimate --imu " + in.string() + " --out x.csv --filter kalman9000");
  CHECK(bad_filter.status == 2);
  CHECK(bad_filter.output.find("kalman9000") != std::string::npos);
  const fs::path params = dir.write("p.txt", "robust.no_such_field = 3\n");
  const Result bad_params = run("estimate --imu " + in.string() + " --out x.csv --params " + params.string());
  CHECK(bad_params.status == 2);
  CHECK(bad_params.output.find("p.txt:1: unknown parameter 'robust.no_such_field'") != std::string::npos);
  const Result bad_bench = run("bench broad " + (dir / "no_such_dir").string());
  CHECK(bad_bench.status == 2);
}

TEST_CASE("cli: rejected readings are reported, and the output stays finite") {
  TempDir dir;
  std::string text = std::string(kHeader) + staticRows(100);
  text += "1.0,nan,0,0,0.1,0.2,9.8,0,25,-43\n";
  text += "1.01,0,0,0,inf,0.2,9.8,0,25,-43\n";
  const fs::path in = dir.write("nan.csv", text);
  const fs::path out = dir / "out.csv";
  const Result r = run("estimate --imu " + in.string() + " --out " + out.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("rejected 1 gyro, 1 accel") != std::string::npos);
  std::ifstream file(out);
  std::stringstream content;
  content << file.rdbuf();
  CHECK(content.str().find("nan") == std::string::npos);
}

TEST_CASE("cli: simulate writes a recording with one row per sample and its truth") {
  TempDir dir;
  const fs::path out = dir / "rec.csv";
  const Result r = run("simulate --motion reach_forward --speed rapid --seconds 5 --seed 7 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream file(out);
  std::string header;
  std::getline(file, header);
  CHECK(header.find("pot_raw") != std::string::npos);
  CHECK(header.find("true_q_w") != std::string::npos);
  CHECK(header.find("true_wrist_z") != std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(file, line);) rows += line.empty() ? 0 : 1;
  CHECK(rows == 501);  // t = 0, 0.01, …, 5.00 at 100 Hz
  // The same seed gives the same file.
  const fs::path again = dir / "again.csv";
  REQUIRE(run("simulate --motion reach_forward --speed rapid --seconds 5 --seed 7 --out " + again.string()).status == 0);
  std::ifstream a(out), b(again);
  CHECK(std::string(std::istreambuf_iterator<char>(a), {}) == std::string(std::istreambuf_iterator<char>(b), {}));
  const Result bad = run("simulate --motion moonwalk --out " + out.string());
  CHECK(bad.status == 2);
  CHECK(bad.output.find("hand_to_mouth") != std::string::npos);  // lists the valid names
}

TEST_CASE("cli: simulate --exercise reach records a patient whom exercise reach scores, and bad options exit 2") {
  TempDir dir;
  const fs::path out = dir / "patient.csv";
  const Result r = run("simulate --exercise reach --level 2 --seed 3 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const Result scored = run("exercise reach --replay " + out.string() + " --level 2 --seed 3 --report " + (dir / "report").string());
  INFO(scored.output);
  REQUIRE(scored.status == 0);
  int touched = 0;
  for (std::size_t at = scored.output.find(": touched"); at != std::string::npos; at = scored.output.find(": touched", at + 1)) {
    ++touched;
  }
  CHECK(touched >= 7);  // of 8: the patient aims at the scorer's own targets (measured 8)
  struct Bad {
    const char* options;
    const char* named;
  };
  for (const Bad& bad : {Bad{"--exercise reach --impairment 1.5", "--impairment"}, Bad{"--exercise reach --seconds 10", "--seconds"},
                         Bad{"--motion reach_forward --impairment 0.5", "--impairment"},
                         Bad{"--exercise reach --motion reach_forward", "--motion"}, Bad{"--exercise jump", "exercise 'jump'"},
                         Bad{"--exercise reach --level 4", "--level"}, Bad{"--exercise reach --shape circle", "--shape"}}) {
    const Result failed = run(std::string("simulate ") + bad.options + " --out " + out.string());
    INFO(bad.options << ": " << failed.output);
    CHECK(failed.status == 2);
    CHECK(failed.output.find(bad.named) != std::string::npos);
  }
}

TEST_CASE("cli: simulate, then track and evaluate the recording") {
  TempDir dir;
  const fs::path rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion hand_to_mouth --speed medium --seconds 8 --seed 2 --out " + rec.string()).status == 0);
  const fs::path arm = dir / "arm.csv";
  const Result tracked = run("track --in " + rec.string() + " --out " + arm.string());
  INFO(tracked.output);
  REQUIRE(tracked.status == 0);
  CHECK(tracked.output.find("lever-arm alignment: ") != std::string::npos);
  std::ifstream file(arm);
  std::string header, first;
  std::getline(file, header);
  CHECK(header == "t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z");
  std::getline(file, first);
  // The first sample is the T-pose: the elbow on +x at l_u = 0.30 m (within mounting and θ0).
  double values[12] = {};
  std::stringstream row(first);
  for (double& v : values) {
    std::string cell;
    std::getline(row, cell, ',');
    v = std::stod(cell);
  }
  CHECK(values[6] == doctest::Approx(0.30).epsilon(0.01));
  CHECK(std::abs(values[7]) < 0.01);
  CHECK(std::abs(values[8]) < 0.01);
  int rows = 1;
  for (std::string line; std::getline(file, line);) rows += line.empty() ? 0 : 1;
  CHECK(rows == 801);

  const Result evaluated = run("evaluate " + rec.string());
  INFO(evaluated.output);
  CHECK(evaluated.status == 0);
  CHECK(evaluated.output.find("elbow cm") != std::string::npos);
  CHECK(evaluated.output.find("Xsens") != std::string::npos);
  CHECK(evaluated.output.find("lever-arm alignment: ") != std::string::npos);
  const Result plain = run("evaluate " + rec.string() + " --lever-arm off");
  CHECK(plain.status == 0);
  CHECK(plain.output.find("lever-arm alignment: off") != std::string::npos);
}

TEST_CASE("cli: track --with-std adds heading_std_deg and tilt_std_deg, nan before G, and madgwick refuses it") {
  TempDir dir;
  const fs::path rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion reach_forward --speed medium --seconds 8 --seed 3 --out " + rec.string()).status == 0);
  const fs::path plain = dir / "plain.csv", with_std = dir / "std.csv";
  REQUIRE(run("track --in " + rec.string() + " --out " + plain.string()).status == 0);
  const Result tracked = run("track --with-std --in " + rec.string() + " --out " + with_std.string());
  INFO(tracked.output);
  REQUIRE(tracked.status == 0);
  std::ifstream a(plain), b(with_std);
  std::string header_a, header_b;
  std::getline(a, header_a);
  std::getline(b, header_b);
  CHECK(header_b == header_a + ",heading_std_deg,tilt_std_deg");
  // The first twelve columns are the plain file's, row by row; the two after them are nan
  // until G is fixed (the 2 s T-pose window) and a positive std, in degrees, from then on.
  int rows = 0, known = 0, unknown_after_known = 0;
  double first_heading_deg = 0.0, last_heading_deg = 0.0, last_tilt_deg = 0.0;
  for (std::string line_a, line_b; std::getline(a, line_a) && std::getline(b, line_b);) {
    ++rows;
    REQUIRE(line_b.rfind(line_a + ",", 0) == 0);
    std::stringstream tail(line_b.substr(line_a.size() + 1));
    std::string heading, tilt;
    std::getline(tail, heading, ',');
    std::getline(tail, tilt, ',');
    if (heading == "nan") {
      CHECK(tilt == "nan");
      unknown_after_known += known > 0;
      continue;
    }
    last_heading_deg = std::stod(heading);
    last_tilt_deg = std::stod(tilt);
    if (known++ == 0) first_heading_deg = last_heading_deg;
  }
  CHECK(rows == 801);
  CHECK(known > 500);  // all but the T-pose window's ~200
  CHECK(known < 700);
  CHECK(unknown_after_known == 0);
  MESSAGE("heading std " << first_heading_deg << " deg at G's fixing, " << last_heading_deg << " at the end; tilt "
                         << last_tilt_deg);
  // A UKF's attitude std is a fraction of a degree to a few degrees, never 0 or a radian read as degrees.
  CHECK(last_heading_deg > 0.01);
  CHECK(last_heading_deg < 20.0);
  CHECK(last_tilt_deg > 0.01);
  CHECK(last_tilt_deg < 20.0);
  const Result madgwick = run("track --with-std --filter madgwick --in " + rec.string() + " --out " + (dir / "m.csv").string());
  CHECK(madgwick.status == 2);
  CHECK(madgwick.output.find("--with-std: filter 'madgwick' keeps no covariance") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "m.csv"));
}

TEST_CASE("cli: track and evaluate refuse recordings they cannot use") {
  TempDir dir;
  const fs::path imu_only = dir.write("imu.csv", std::string(kHeader) + staticRows(50));
  const Result no_angle = run("track --in " + imu_only.string() + " --out " + (dir / "a.csv").string());
  CHECK(no_angle.status == 2);
  CHECK(no_angle.output.find("no elbow_deg or pot_raw") != std::string::npos);
  const Result no_truth = run("evaluate " + imu_only.string());
  CHECK(no_truth.status == 2);
  CHECK(no_truth.output.find("no truth columns") != std::string::npos);
  const Result bad_side = run("track --in " + imu_only.string() + " --out x.csv --side middle");
  CHECK(bad_side.status == 2);
  const Result bad_lever = run("track --in " + imu_only.string() + " --out x.csv --lever-arm maybe");
  CHECK(bad_lever.status == 2);
  CHECK(bad_lever.output.find("--lever-arm: 'maybe', expected on or off") != std::string::npos);
}

TEST_CASE("cli: a recording with no still T-pose is refused with exit status 2, naming the file and the reason") {
  TempDir dir;
  // The arm held still for 8 s, but hanging: still, never a T-pose (fixed seed 3).
  const armtracker::sim::JointPose hanging{0.0, 0.0, 0.0, 5.0 * armtracker::kRadPerDeg};
  const fs::path recording = dir / "hanging.csv";
  armtracker::io::writeArmRecording(
      recording, armtracker::sim::toRecording(armtracker::sim::simulate(
                     armtracker::sim::ArmTrajectory({{0.0, hanging}, {8.0, hanging}}),
                     armtracker::sim::SensorModelParams{}, armtracker::ArmGeometry{}, 8.0, 3)));
  const std::string expected = recording.string() + ": no still T-pose to define G";
  for (const std::string& command :
       {"track --in " + recording.string() + " --out " + (dir / "arm.csv").string(), "evaluate " + recording.string(),
        "export --in " + recording.string() + " --format bvh --out " + (dir / "arm.bvh").string()}) {
    INFO(command);
    const Result r = run(command);
    CHECK(r.status == 2);
    CHECK(r.output.find(expected) != std::string::npos);
    CHECK(r.output.find("below horizontal") != std::string::npos);
    CHECK(r.output.find("--help") == std::string::npos);  // the file is wrong, not the command line
  }
  CHECK_FALSE(fs::exists(dir / "arm.csv"));
  // accmag needs no T-pose: the same recording tracks in ENU.
  CHECK(run("track --init accmag --in " + recording.string() + " --out " + (dir / "enu.csv").string()).status == 0);
}

TEST_CASE("cli: bench arm prints the suite's errors beside the paper's") {
  const Result r = run("bench arm --filter robust");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("12 motions x 3 speeds x 2 seeds") != std::string::npos);
  CHECK(r.output.find("speed rapid") != std::string::npos);
  CHECK(r.output.find("all trials") != std::string::npos);
  CHECK(r.output.find("paper's reported RMSE") != std::string::npos);
  CHECK(r.output.find("lever-arm alignment on") != std::string::npos);
  // The consistency columns, per trial and in the mean: a number where the covariance exists.
  CHECK(r.output.find("NEES") != std::string::npos);
  CHECK(r.output.find("reach_forward rapid seed 2") != std::string::npos);
  std::istringstream lines(r.output);
  double nees = -1.0, within_pct = -1.0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("all trials", 0) != 0) continue;
    std::istringstream words(line.substr(std::string("all trials").size()));
    double elbow_cm = 0, wrist_cm = 0, upper_deg = 0, angle_deg = 0;
    words >> elbow_cm >> wrist_cm >> upper_deg >> angle_deg >> nees >> within_pct;
  }
  CHECK(nees > 0.0);
  CHECK(within_pct > 0.0);
  CHECK(within_pct <= 100.0);
  const Result bad_seeds = run("bench arm --seeds 0");
  CHECK(bad_seeds.status == 2);
  CHECK(bad_seeds.output.find("--seeds: expected a whole number in [1, 100]") != std::string::npos);
}

TEST_CASE("cli: bench arm --suite disturbed prints each trial's heading deflection, hard-iron the clean table") {
  const Result r = run("bench arm --suite disturbed --filter madgwick");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("arm suite disturbed: 16 trials") != std::string::npos);
  CHECK(r.output.find("worst +5 s:") != std::string::npos);
  CHECK(r.output.find("stays") != std::string::npos);
  // Madgwick's filter follows the magnetometer fully, so the mean peak must be about the
  // field's turn, atan(m / 24 µT) for m = 5..40 µT (12°..59°): a disturbance lost on its way
  // to the readings, or a metric that missed it, would give a fraction of a degree.
  std::istringstream lines(r.output);
  std::string line;
  double mean_peak_deg = -1.0;
  while (std::getline(lines, line)) {
    if (line.rfind("mean ", 0) != 0) continue;
    std::istringstream words(line);
    std::string label;
    double elbow_cm = 0, wrist_cm = 0;
    words >> label >> elbow_cm >> wrist_cm >> mean_peak_deg;
  }
  CHECK(mean_peak_deg > 15.0);
  const Result iron = run("bench arm --suite hard-iron --filter robust");
  CHECK(iron.status == 0);
  CHECK(iron.output.find("arm suite hard-iron (3 uT, uncalibrated): 12 motions x 3 speeds x 2 seeds") != std::string::npos);
  CHECK(iron.output.find("all trials") != std::string::npos);
  const Result bad_suite = run("bench arm --suite noisy");
  CHECK(bad_suite.status == 2);
  CHECK(bad_suite.output.find("suite 'noisy' is unknown, expected one of: clean, disturbed, hard-iron") != std::string::npos);
  const Result seeds = run("bench arm --suite disturbed --seeds 3");
  CHECK(seeds.status == 2);
  CHECK(seeds.output.find("--seeds goes with --suite clean or hard-iron") != std::string::npos);
}

TEST_CASE("cli: --lever-arm off tracks with the T-pose alignment alone, and differs from on") {
  TempDir dir;
  const fs::path rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion reach_up --speed rapid --seconds 10 --seed 1 --out " + rec.string()).status == 0);
  const fs::path on = dir / "on.csv", off = dir / "off.csv";
  REQUIRE(run("track --in " + rec.string() + " --out " + on.string()).status == 0);
  REQUIRE(run("track --in " + rec.string() + " --lever-arm off --out " + off.string()).status == 0);
  const Result evaluated = run("evaluate " + rec.string());
  INFO(evaluated.output);
  // A brisk reach: the fit is accepted and turns G.
  CHECK(evaluated.output.find("lever-arm alignment: G turned") != std::string::npos);
  std::ifstream a(on), b(off);
  std::string line_a, line_b;
  int differing = 0, rows = 0;
  while (std::getline(a, line_a) && std::getline(b, line_b)) {
    ++rows;
    differing += line_a != line_b ? 1 : 0;
  }
  CHECK(rows == 1 + 1001);  // the header, then 10 s at 100 Hz and the sample at t = 0
  // The T-pose row is the identity either way; the motion after it is turned by the fit.
  CHECK(differing > 900);
}

TEST_CASE("cli: track --yaw-reset-at re-aligns G from that sample on, as the recording's own reset line does, and bad times exit 2") {
  TempDir dir;
  const fs::path rec = dir / "rec.csv";
  REQUIRE(run("simulate --motion reach_up --speed medium --seconds 10 --seed 1 --out " + rec.string()).status == 0);
  const fs::path plain = dir / "plain.csv", reset = dir / "reset.csv", recorded = dir / "recorded.csv";
  REQUIRE(run("track --in " + rec.string() + " --lever-arm off --out " + plain.string()).status == 0);
  const Result r = run("track --in " + rec.string() + " --lever-arm off --yaw-reset-at 6.5 --out " + reset.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("yaw reset: G re-aligned at 6.50 s") != std::string::npos);
  // The same reset as a line in the recording (as the viewer's recorder writes it).
  std::ifstream in(rec);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path rec_with_line = dir / "rec-reset.csv";
  std::ofstream(rec_with_line) << text << "# yaw_reset t_s=6.5\n";
  REQUIRE(run("track --in " + rec_with_line.string() + " --lever-arm off --out " + recorded.string()).status == 0);
  std::ifstream a(plain), b(reset), c(recorded);
  std::string line_a, line_b, line_c;
  int rows = 0, differing_before = 0, differing_after = 0, differing_recorded = 0;
  while (std::getline(a, line_a) && std::getline(b, line_b) && std::getline(c, line_c)) {
    ++rows;
    differing_recorded += line_b != line_c ? 1 : 0;
    if (rows == 1) continue;  // the header
    (std::stod(line_a) < 6.5 ? differing_before : differing_after) += line_a != line_b ? 1 : 0;
  }
  CHECK(rows == 1 + 1001);
  CHECK(differing_before == 0);
  CHECK(differing_after > 300);  // the arm's heading in G moved from 6.5 s on
  CHECK(differing_recorded == 0);

  CHECK(run("evaluate " + rec.string() + " --yaw-reset-at 0 --yaw-reset-at 7").status == 0);
  CHECK(run("export --in " + rec.string() + " --format angles --yaw-reset-at 7 --out " + (dir / "a.csv").string()).status == 0);
  for (const char* bad : {"99", "-1", "abc", "7s"}) {
    const Result refused = run("track --in " + rec.string() + " --yaw-reset-at " + bad + " --out " + (dir / "x.csv").string());
    INFO(refused.output);
    CHECK(refused.status == 2);
    CHECK(refused.output.find(std::string("--yaw-reset-at: '") + bad + "', expected a time in seconds within " +
                              rec.string() + "'s samples, 0 to 10 s") != std::string::npos);
  }
  const Result with_device = run("track --device /dev/null --yaw-reset-at 1 --out " + (dir / "x.csv").string());
  CHECK(with_device.status == 2);
  CHECK(with_device.output.find("--yaw-reset-at goes with --in") != std::string::npos);
}
