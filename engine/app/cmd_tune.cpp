// armtracker tune: the robust filter's noises fitted to a recording without its truth (NIS
// consistency, tuning/autotune.hpp, the viewer's auto-tune), written as a params file that
// `track --params` reads; or, with --check, the consistency of the given params alone.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "armtracker/io/arm_recording.hpp"
#include "armtracker/io/csv_table.hpp"
#include "armtracker/io/filter_params_io.hpp"
#include "armtracker/tuning/autotune.hpp"
#include "armtracker/ui/tune_report.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "filter_options.hpp"
#include "progress.hpp"

namespace armtracker::cli {

namespace {

struct TuneArgs {
  std::string in;
  std::optional<std::string> out;
  bool check = false;
  FilterArgs filter;  // params_file only: tune fits the robust filter
};

// A recording that cannot be opened is bad input (exit 2) as much as a malformed one.
ArmRecording readRecording(const std::string& in) {
  try {
    return io::readArmRecording(in);
  } catch (const io::CsvError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--in: ") + e.what());
  }
}

std::string secondsText(double value_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value_s);
  return text;
}

// What the one line of --check and the report's NIS line leave out: the window's span and
// counts, and the whole recording the fit works on.
void printConsistencyDetails(const tuning::NisSummary& s, double skip_initial_s) {
  std::printf("  window: t %s..%s s, the last %s s as the viewer's meter; %zu accel, %zu mag updates; accel %s, mag %s\n",
              secondsText(s.window.from_t_s).c_str(), secondsText(s.window.to_t_s).c_str(),
              secondsText(tuning::kNisWindow_s).c_str(), s.window.accel.count, s.window.mag.count,
              tuning::nisVerdictText(s.window.accel.verdict), tuning::nisVerdictText(s.window.mag.verdict));
  std::printf("  whole recording after its first %s s (what the fit uses): %s; NIS cost %.3g\n",
              secondsText(skip_initial_s).c_str(), ui::nisMeans(s.whole).c_str(), s.cost);
}

int runTune(const TuneArgs& args) {
  if (args.check == args.out.has_value()) throw UsageError("give --out PARAMS.txt (fit) or --check (no fit), one of them");
  FilterConfig start = filterConfig(args.filter);
  const ArmRecording recording = readRecording(args.in);
  const tuning::AutoTuneParams tune;
  if (args.check) {
    const tuning::NisSummary s = tuning::evaluateNis(recording, start.robust, tune.skip_initial_s);
    std::printf("nis: %s\n", ui::nisMeans(s.window).c_str());
    printConsistencyDetails(s, tune.skip_initial_s);
    return 0;
  }
  ArmTrackingParams tracking;
  tracking.filters = start;
  std::unique_ptr<Progress> progress;  // made at the first run, when the total is known
  const tuning::AutoTuneResult r = asUsage([&] {
    return tuning::autoTune(recording, tracking, tune, [&](int done, int total) {
      if (!progress) progress = std::make_unique<Progress>(args.in + ": auto-tune filter run", static_cast<std::size_t>(total));
      progress->update(static_cast<std::size_t>(done));
    });
  });
  progress.reset();
  FilterConfig tuned = start;
  tuned.robust = r.params;
  io::writeFilterParams(*args.out, tuned,
                        "armtracker tune --in " + args.in + (args.filter.params_file ? " --params " + *args.filter.params_file : "") +
                            ": the robust filter's noises fitted by NIS consistency (no truth used)");
  std::printf("%s: %zu samples; noises fitted by NIS consistency, without the truth\n", args.in.c_str(), recording.samples.size());
  std::printf("  %s\n", ui::tunedNoiseChanges(start.robust, r.params, tune, "\n  ").c_str());
  std::printf("nis: %s\n", ui::nisMeanChanges(r.before.window, r.after.window).c_str());
  printConsistencyDetails(r.after, tune.skip_initial_s);
  std::printf("  NIS cost %.3g -> %.3g, %d filter runs\n", r.before.cost, r.after.cost, r.evaluations);
  if (r.orientation_rmse_before_deg && r.orientation_rmse_after_deg) {
    std::printf("truth (information only, not used by the fit): upper-arm orientation RMSE %.3g -> %.3g deg\n",
                *r.orientation_rmse_before_deg, *r.orientation_rmse_after_deg);
  }
  std::printf("wrote %s\n", args.out->c_str());
  return 0;
}

}  // namespace

void addTune(CLI::App& app, Commands& commands) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* command = app.add_subcommand("tune", "fit the robust filter's noises to a recording, without its truth");
  command->footer(
      "Fits the robust filter's accel direction, mag heading and gyro noises so that the mean NIS of\n"
      "each measurement equals its degrees of freedom (accel 2, mag heading 1): the viewer's auto-tune\n"
      "(docs/filters-and-results.md, \"Tuning the noises\"). The cost is sum ln^2(mean NIS / dof) over\n"
      "the recording after its first 3 s; truth columns, if any, give only an RMSE printed for\n"
      "information. --out writes every filter parameter (START's, the fitted noises replaced) as\n"
      "'section.field = value' lines that `track --params` reads. --check fits nothing and prints\n"
      "'nis: accel mean A (dof 2), mag mean M (dof 1)' over the last 10 s, the window of the\n"
      "viewer's meter, then the window's details and the whole recording's means.");
  command->add_option("--in", args->in, "the recording (its IMU columns)")->type_name("REC.csv")->required();
  command->add_option("--out", args->out, "the params file written (whole or not at all)")->type_name("PARAMS.txt");
  command->add_flag("--check", args->check, "print the NIS of the params instead of fitting");
  command->add_option("--params", args->filter.params_file, "the start params (default: the defaults)")->type_name("START.txt");
  commands.push_back({command, [args] { return runTune(*args); }});
}

}  // namespace armtracker::cli
