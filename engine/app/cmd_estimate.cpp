// armtracker estimate: one orientation filter over one IMU CSV.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "armtracker/io/imu_csv.hpp"
#include "commands.hpp"
#include "filter_options.hpp"
#include "run_filter.hpp"

namespace armtracker::cli {

namespace {

struct EstimateArgs {
  std::string in;
  std::string out;
  FilterArgs filter;
};

int runEstimate(const EstimateArgs& args) {
  const FilterConfig config = filterConfig(args.filter);
  const std::string name = filterName(args.filter);
  const io::ImuRecording recording = io::readImuCsv(args.in);
  auto filter = makeFilter(name, config);
  const FilterRun run = runFilter(*filter, recording);
  std::vector<double> t_s;
  t_s.reserve(recording.samples.size());
  for (const auto& s : recording.samples) t_s.push_back(s.t_s);
  io::writeQuaternionCsv(args.out, t_s, run.q_world_from_sensor);
  reportRejections(args.in.c_str(), filter->rejections());
  std::fprintf(stderr, "%s: %zu samples through '%s' -> %s\n", args.in.c_str(), recording.samples.size(), name.c_str(),
               args.out.c_str());
  return 0;
}

}  // namespace

void addEstimate(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<EstimateArgs>();
  CLI::App* command = app.add_subcommand("estimate", "run an orientation filter over an IMU CSV, write quaternions");
  command->footer(
      "Reads a CSV with columns t, gyr_x..z (rad/s), acc_x..z (m/s^2), mag_x..z (uT); other columns\n"
      "are ignored and '#' lines skipped. Writes t,q_w,q_x,q_y,q_z: one row per input sample, the\n"
      "sensor-to-earth (ENU) orientation, initialised from accelerometer + magnetometer, in one causal\n"
      "pass. Rejected readings are counted on stderr.");
  command->add_option("--imu", args->in, "the IMU recording")->type_name("IN.csv")->required();
  command->add_option("--out", args->out, "the quaternions written")->type_name("OUT.csv")->required();
  addFilterOptions(*command, args->filter, FilterCount::kOne);
  commands.push_back({command, [args] { return runEstimate(*args); }});
}

}  // namespace armtracker::cli
