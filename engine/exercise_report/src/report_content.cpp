#include "report_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armtracker/exercise/range_of_motion.hpp"

namespace armtracker::exercise_report {

namespace {

using namespace exercise;

template <typename... T>
std::string format(const char* pattern, T... values) {
  char buf[160];
  std::snprintf(buf, sizeof buf, pattern, values...);
  return buf;
}

// A measured angle to 0.1°, a normal value (a whole number) without decimals.
std::string degrees(double v) { return format("%.1f°", v); }
std::string normalDegrees(double v) { return format("%.0f°", v); }

// "69 % of normal".
std::string shareOfNormal(double max_deg, double normal_deg) {
  return format("%.0f %% of normal", 100.0 * max_deg / normal_deg);
}

const char* movementLabel(RomMovement m) {
  switch (m) {
    case RomMovement::kShoulderFlexion: return "shoulder flexion";
    case RomMovement::kShoulderAbduction: return "shoulder abduction";
    case RomMovement::kElbowFlexion: return "elbow flexion";
  }
  return "";
}

// "figure eight" for figure_eight: the command line's name in words.
std::string shapeLabel(PathShape shape) {
  std::string label = pathShapeName(shape);
  std::replace(label.begin(), label.end(), '_', ' ');
  return label;
}

std::string scoreMeaning(const ExerciseSummary& s) {
  switch (s.config.kind) {
    case ExerciseKind::kReach:
      return format("%d–%d points per touched target, more for a faster reach; 0 for a missed one", kReachTargetMinPoints,
                    kReachTargetMaxPoints);
    case ExerciseKind::kPathFollowing: return "percent of samples within the tolerance of the path";
    case ExerciseKind::kRangeOfMotion:
      return std::string("the ") + movementLabel(s.config.movement) + " maximum as percent of its normal range";
  }
  return "";
}

}  // namespace

ReportContent reportContent(const ExerciseSummary& s, const ReportInfo& info) {
  const ExerciseConfig& c = s.config;
  ReportContent r;
  switch (c.kind) {
    case ExerciseKind::kReach: r.title = "Reach exercise report"; break;
    case ExerciseKind::kRangeOfMotion: r.title = "Range-of-motion exercise report"; break;
    case ExerciseKind::kPathFollowing: r.title = "Path-following exercise report"; break;
  }
  std::string patient = info.patient_name;
  if (!info.patient_id.empty()) patient += (patient.empty() ? "ID " : " (ID ") + info.patient_id + (patient.empty() ? "" : ")");
  r.facts.emplace_back("Patient", patient.empty() ? "not given" : patient);
  r.facts.emplace_back("Date", info.date.empty() ? "not given" : info.date);
  r.facts.emplace_back("Side", c.geometry.side == ArmSide::kRight ? "right arm" : "left arm");
  std::string exercise;
  switch (c.kind) {
    case ExerciseKind::kReach: exercise = format("reach, %zu targets (seed %u)", s.targets.size(), c.seed); break;
    case ExerciseKind::kRangeOfMotion: exercise = std::string("range of motion, counting ") + movementLabel(c.movement); break;
    case ExerciseKind::kPathFollowing: exercise = std::string("path following, ") + shapeLabel(c.shape); break;
  }
  r.facts.emplace_back("Exercise", exercise);
  r.facts.emplace_back("Level", format("%d of 3", c.level));
  r.facts.emplace_back("Duration", format("%.1f s (%d samples)", s.duration_s, s.samples));
  r.facts.emplace_back("Arm", format("upper arm %.2f m, forearm %.2f m", c.geometry.upper_arm_length_m,
                                     c.geometry.forearm_length_m));
  if (!info.source.empty()) r.facts.emplace_back("Recording", info.source);

  r.columns = {"Measure", "Result", "Normal / maximum", "Note"};
  r.rows.push_back({"Score", format("%d", s.score), format("of %d points", s.score_max), scoreMeaning(s), true});
  std::string reps_note;
  switch (c.kind) {
    case ExerciseKind::kReach: reps_note = "targets touched"; break;
    case ExerciseKind::kPathFollowing: reps_note = s.path && s.path->closed ? "laps" : "out-and-back traversals"; break;
    case ExerciseKind::kRangeOfMotion: {
      const RomParams p = romParamsForLevel(c.movement, c.level, c.geometry.side);
      reps_note = format("%s to %.0f° and back below %.0f°", movementLabel(c.movement), p.target_deg, p.return_deg);
      break;
    }
  }
  r.rows.push_back({"Repetitions", format("%d", s.repetitions), "", reps_note});
  const RomExtremes& e = s.rom;
  r.rows.push_back({"Shoulder flexion, maximum", degrees(e.flexion_max_deg), normalDegrees(kNormalFlexionDeg),
                    shareOfNormal(e.flexion_max_deg, kNormalFlexionDeg)});
  r.rows.push_back({"Shoulder extension, maximum", degrees(e.extension_max_deg), normalDegrees(kNormalExtensionDeg),
                    shareOfNormal(e.extension_max_deg, kNormalExtensionDeg)});
  r.rows.push_back({"Shoulder abduction, maximum", degrees(e.abduction_max_deg), normalDegrees(kNormalAbductionDeg),
                    shareOfNormal(e.abduction_max_deg, kNormalAbductionDeg)});
  r.rows.push_back({"Shoulder adduction, maximum", degrees(e.adduction_max_deg), "—", "no agreed normal value"});
  r.rows.push_back({"Elbow flexion, maximum", degrees(e.elbow_flexion_max_deg), normalDegrees(kNormalElbowFlexionDeg),
                    shareOfNormal(e.elbow_flexion_max_deg, kNormalElbowFlexionDeg)});
  r.rows.push_back({"Elbow flexion, least", degrees(e.elbow_flexion_min_deg), normalDegrees(0.0), "the most extended elbow; full extension is 0°"});
  if (c.kind == ExerciseKind::kReach) {
    int touched = 0, missed = 0;
    double sum_s = 0.0;
    for (const ReachTargetResult& t : s.targets) {
      if (t.touched_t_s && t.reachTime_s()) ++touched, sum_s += *t.reachTime_s();
      missed += (t.ended_t_s && !t.touched_t_s) ? 1 : 0;
    }
    r.rows.push_back({"Targets touched", format("%d", touched), format("of %zu", s.targets.size()),
                      format("%d missed (time limit %.0f s)", missed, s.time_limit_s)});
    r.rows.push_back({"Reach time, mean", touched ? format("%.2f s", sum_s / touched) : "—", "",
                      "from a target's appearance to the entry that began the hold"});
  }
  if (c.kind == ExerciseKind::kPathFollowing && s.path) {
    r.rows.push_back({"Deviation, RMS", format("%.1f mm", 1e3 * s.path_stats.rmsDeviation_m()),
                      format("tolerance %.0f mm", 1e3 * s.tolerance_m), "wrist to the nearest point of the path"});
    r.rows.push_back({"Deviation, maximum", format("%.1f mm", 1e3 * s.path_stats.max_deviation_m), "", ""});
    r.rows.push_back({"Within tolerance", format("%.0f %%", 100.0 * s.path_stats.withinFraction()), "of samples", ""});
    r.rows.push_back({"Path length", format("%.2f m", s.path->length_m), "", shapeLabel(c.shape)});
  }
  r.notes.push_back("Angles are the ISB shoulder angles (Wu et al. 2005) relative to the trunk in the starting T-pose; "
                    "flexion and extension are elevation in the sagittal plane, abduction and adduction in the "
                    "frontal plane. Normal ranges: AAOS, \"Joint motion: method of measuring and recording\" (1965).");
  r.notes.push_back("Positions are in frame G, the T-pose frame: origin at the shoulder, x to the person's right, "
                    "y forward, z up, in metres. The trunk is assumed upright and still.");
  return r;
}

}  // namespace armtracker::exercise_report
