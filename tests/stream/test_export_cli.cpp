// `armtracker export` end to end: a simulated recording (and one the live recorder wrote)
// exported as BVH, angles and glTF; the tracking options as track takes them; bad input gives
// the documented exit status and message.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "armtracker/export/angles_csv.hpp"
#include "armtracker/export/bvh.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/recorder.hpp"
#include "armtracker/io/text_file.hpp"
#include "armtracker/sim/arm_motion.hpp"
#include "armtracker/sim/sensor_model.hpp"
#include "armtracker/tracking/arm_tracking.hpp"
#include "glb_arm_check.hpp"
#include "support/run_command.hpp"

using namespace armtracker;
namespace fs = std::filesystem;

namespace {

// One folder per process: ctest runs each case in its own process, two at a time, and they
// write files of the same names (a case reading the recording another is rewriting fails).
fs::path scratchDir() {
  const fs::path dir = fs::path(ARMTRACKER_BINARY_DIR) / "stream_test_files" / ("export-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

fs::path simulatedRecording() {
  const fs::path file = scratchDir() / "export_sim.csv";
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kReachUp;
  spec.duration_s = 8.0;
  spec.seed = 9;
  io::writeArmRecording(file, sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{},
                                                             ArmGeometry{}, spec.duration_s, spec.seed)));
  return file;
}

test::CommandResult exportCommand(const std::string& arguments) {
  return test::runCommand(std::string(ARMTRACKER_EXE) + " export " + arguments);
}

// The first line of `output` that starts with `prefix`, or empty.
std::string lineStarting(const std::string& output, const std::string& prefix) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return {};
}

}  // namespace

TEST_CASE("export: bvh and angles from a simulated recording") {
  const fs::path in = simulatedRecording();
  const std::size_t samples = io::readArmRecording(in).samples.size();
  const fs::path bvh = scratchDir() / "export_sim.bvh";
  const auto r = exportCommand("--in " + in.string() + " --format bvh --out " + bvh.string());
  REQUIRE_MESSAGE(r.status == 0, r.output);
  const exports::BvhFile file = exports::readBvh(bvh);
  CHECK(file.frames.size() == samples);
  CHECK(file.frame_time_s == doctest::Approx(0.01));

  const fs::path fps30 = scratchDir() / "export_sim_30.bvh";
  REQUIRE(exportCommand("--in " + in.string() + " --format bvh --fps 30 --out " + fps30.string()).status == 0);
  CHECK(exports::readBvh(fps30).frame_time_s == doctest::Approx(1.0 / 30.0));

  const fs::path angles = scratchDir() / "export_sim_angles.csv";
  REQUIRE(exportCommand("--in " + in.string() + " --format angles --out " + angles.string()).status == 0);
  const io::CsvColumns c = io::readCsvColumns(angles, {"t", "plane_of_elevation_deg", "elevation_deg", "axial_rotation_deg", "elbow_flexion_deg"});
  CHECK(c.rows() == samples);
}

TEST_CASE("export: assimp (an independent importer) reads the BVH's hierarchy and animation") {
  if (test::runCommand("command -v assimp").status != 0) {
    MESSAGE("skipped: assimp not installed (Debian package assimp-utils)");
    return;
  }
  const fs::path in = simulatedRecording();
  const fs::path bvh = scratchDir() / "export_assimp.bvh";
  REQUIRE(exportCommand("--in " + in.string() + " --format bvh --out " + bvh.string()).status == 0);
  const auto info = test::runCommand("assimp info " + test::shellQuoted(bvh.string()));
  REQUIRE_MESSAGE(info.status == 0, info.output);
  // 19 joints + 5 end sites; one channel per joint.
  CHECK(info.output.find("Nodes:              24") != std::string::npos);
  CHECK(info.output.find("Animations:         1") != std::string::npos);
  CHECK(info.output.find("Animation Channels: 19") != std::string::npos);
}

TEST_CASE("export: a recording written by the live recorder exports too") {
  const ArmRecording source = io::readArmRecording(simulatedRecording());
  const fs::path live = scratchDir() / "export_live.csv";
  {
    io::Recorder recorder({.file = live});
    for (std::size_t i = 0; i < source.samples.size(); ++i) {
      io::RecordRow row;
      row.t_s = source.samples[i].t_s;
      row.gyro_sensor_rad_s = source.samples[i].gyro_sensor_rad_s;
      row.accel_sensor_mps2 = source.samples[i].accel_sensor_mps2;
      row.mag_sensor_ut = source.samples[i].mag_sensor_ut;
      row.pot_counts = source.pot_raw[i];
      recorder.append(row);
    }
  }
  const fs::path bvh = scratchDir() / "export_live.bvh";
  const auto r = exportCommand("--in " + live.string() + " --format bvh --out " + bvh.string());
  REQUIRE_MESSAGE(r.status == 0, r.output);
  CHECK(exports::readBvh(bvh).frames.size() == source.samples.size());
}

TEST_CASE("export: gltf writes the animated human, or says this build lacks the model") {
  const fs::path in = simulatedRecording();
  const fs::path glb = scratchDir() / "export_sim.glb";
  fs::remove(glb);
  const auto r = exportCommand("--in " + in.string() + " --format gltf --out " + glb.string());
  if (r.output.find("not available in this build") != std::string::npos) {
    CHECK(r.status == 1);
    CHECK_FALSE(fs::exists(glb));
    MESSAGE("glTF export not built here (engine/model absent): " << r.output);
    return;
  }
  REQUIRE_MESSAGE(r.status == 0, r.output);
  const auto v = test::validateGltf(glb.string());
  if (v.status == 3 || v.status == 127) {
    MESSAGE("skipped the validator: " << v.output);
    return;
  }
  MESSAGE("Khronos validator on the exported human: " << v.output);
  CHECK(v.output.rfind("errors 0 ", 0) == 0);
  // Re-read against the same recording tracked here (the command's defaults).
  const ArmTrack track = trackRecording(io::readArmRecording(in), ArmTrackingParams{});
  const std::string text = io::readTextFile(glb);
  const test::GlbArmKeys keys = test::readGlbArmAnimation(std::vector<std::uint8_t>(text.begin(), text.end()),
                                                          "rightUpperArm", "rightLowerArm", "rightHand");
  REQUIRE(keys.t_s.size() == track.t_s.size());
  double max_error_m = 0.0;
  for (std::size_t k = 0; k < keys.t_s.size(); ++k) max_error_m = std::max(max_error_m, (keys.wrist_G_m[k] - track.wrist_G_m[k]).norm());
  MESSAGE("glTF human: animated wrist vs tracked wrist, max " << max_error_m * 1e6 << " um");
  CHECK(max_error_m < 1e-5);  // float32 keys and offsets on a 0.55 m arm
}

TEST_CASE("export: --lever-arm on|off tracks as track does and prints track's line about the alignment") {
  // A brisk reach, on which the lever-arm fit is accepted and turns G (as in tests/cli).
  const fs::path in = scratchDir() / "export_lever.csv";
  sim::MotionSpec spec;
  spec.motion = sim::Motion::kReachUp;
  spec.speed = sim::Speed::kRapid;
  spec.duration_s = 10.0;
  spec.seed = 1;
  io::writeArmRecording(in, sim::toRecording(sim::simulate(sim::ArmTrajectory(spec), sim::SensorModelParams{},
                                                           ArmGeometry{}, spec.duration_s, spec.seed)));
  const ArmRecording recording = io::readArmRecording(in);
  const std::string prefix = in.string() + ": lever-arm alignment: ";
  struct Exported {
    std::string line, angles;  // what it printed about the alignment, and the file
  };
  const auto exportWith = [&](bool lever_arm) {
    const std::string lever = lever_arm ? "on" : "off";
    CAPTURE(lever);
    const fs::path out = scratchDir() / ("export_lever_" + lever + ".csv");
    const std::string options = "--in " + in.string() + " --lever-arm " + lever;
    const auto exported = exportCommand(options + " --format angles --out " + out.string());
    REQUIRE_MESSAGE(exported.status == 0, exported.output);
    const auto tracked = test::runCommand(std::string(ARMTRACKER_EXE) + " track " + options + " --out " +
                                          (scratchDir() / "export_lever_track.csv").string());
    REQUIRE_MESSAGE(tracked.status == 0, tracked.output);
    const Exported e{lineStarting(exported.output, prefix), io::readTextFile(out)};
    CHECK(e.line == lineStarting(tracked.output, prefix));
    // The file holds the angles of the recording tracked with that setting.
    ArmTrackingParams params;
    params.lever_arm_alignment = lever_arm;
    CHECK(e.angles == exports::isbAnglesCsvText(trackRecording(recording, params), ArmSide::kRight));
    return e;
  };
  const Exported off = exportWith(false), on = exportWith(true);
  CHECK(off.line == prefix + "off");
  CHECK(on.line.rfind(prefix + "G turned ", 0) == 0);
  // The turn is the IMU's mounting on the arm: it changes the humerus's angles in most rows
  // and the elbow flexion (the potentiometer's) in none.
  std::istringstream off_rows(off.angles), on_rows(on.angles);
  std::string off_row, on_row;
  int rows = 0, differing = 0, elbow_differing = 0;
  while (std::getline(off_rows, off_row) && std::getline(on_rows, on_row)) {
    ++rows;
    differing += off_row != on_row ? 1 : 0;
    elbow_differing += off_row.substr(off_row.rfind(',')) != on_row.substr(on_row.rfind(',')) ? 1 : 0;
  }
  CHECK(rows == 1 + 1001);  // the header, then 10 s at 100 Hz and the sample at t = 0
  CHECK(differing > 900);
  CHECK(elbow_differing == 0);
}

TEST_CASE("export: track's other options — --init only as tpose, with the reason, --help lists them") {
  const fs::path in = simulatedRecording();
  const fs::path bvh = scratchDir() / "export_init.bvh";
  const auto tpose = exportCommand("--in " + in.string() + " --format bvh --init tpose --lever-arm off --out " + bvh.string());
  CHECK_MESSAGE(tpose.status == 0, tpose.output);
  const auto accmag = exportCommand("--in " + in.string() + " --format bvh --init accmag --out " + bvh.string());
  CHECK(accmag.status == 2);
  CHECK(accmag.output.find("--init: 'accmag', expected tpose (the default): the exports need the T-pose frame G") !=
        std::string::npos);
  const auto lever = exportCommand("--in " + in.string() + " --format bvh --lever-arm maybe --out " + bvh.string());
  CHECK(lever.status == 2);
  CHECK(lever.output.find("--lever-arm: 'maybe', expected on or off") != std::string::npos);
  const auto help = exportCommand("--help");
  CHECK(help.status == 0);
  for (const char* option : {"--upper-arm M", "--forearm M", "--side right|left", "--init tpose", "--lever-arm on|off",
                             "--filter NAME", "--params FILE", "--fps HZ"}) {
    CAPTURE(option);
    CHECK(help.output.find(option) != std::string::npos);
  }
}

TEST_CASE("export: bad input — exit status and a message naming the problem") {
  const fs::path in = simulatedRecording();
  const auto unwritable = exportCommand("--in " + in.string() + " --format bvh --out /nonexistent-armtracker/x.bvh");
  CHECK(unwritable.status == 1);
  CHECK(unwritable.output.find("'/nonexistent-armtracker/x.bvh'") != std::string::npos);

  const auto full = exportCommand("--in " + in.string() + " --format angles --out /dev/full");
  CHECK(full.status == 1);
  CHECK(full.output.find("/dev/full") != std::string::npos);

  const fs::path broken = scratchDir() / "export_broken.csv";
  std::string text = io::readTextFile(in);
  text[text.find('\n', text.find('\n') + 1) + 1] = 'x';  // first data row's t
  io::writeTextFile(broken, text);
  const auto malformed = exportCommand("--in " + broken.string() + " --format bvh --out " + (scratchDir() / "b.bvh").string());
  CHECK(malformed.status == 2);
  CHECK(malformed.output.find(broken.string() + ":3:1") != std::string::npos);

  const auto format = exportCommand("--in " + in.string() + " --format fbx --out x.fbx");
  CHECK(format.status == 2);
  CHECK(format.output.find("--format: 'fbx', expected bvh, gltf or angles") != std::string::npos);

  const auto missing = exportCommand("--in /nonexistent-armtracker.csv --format bvh --out x.bvh");
  CHECK(missing.status == 2);
  CHECK(missing.output.find("/nonexistent-armtracker.csv") != std::string::npos);
}
