#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "armtracker/exercise_report/report.hpp"

namespace armtracker::exercise_report {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json number(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json angle(double max_deg, std::optional<double> normal_deg) {
  return {{"max_deg", number(max_deg)}, {"normal_deg", number(normal_deg)}};
}

}  // namespace

void writeSummaryJson(const std::filesystem::path& file, const exercise::ExerciseSummary& s, const ReportInfo& info) {
  using namespace exercise;
  const ExerciseConfig& c = s.config;
  json j;
  j["exercise"] = exerciseKindName(c.kind);
  j["level"] = c.level;
  j["seed"] = c.seed;
  j["side"] = c.geometry.side == ArmSide::kRight ? "right" : "left";
  j["upper_arm_m"] = c.geometry.upper_arm_length_m;
  j["forearm_m"] = c.geometry.forearm_length_m;
  j["samples"] = s.samples;
  j["start_s"] = number(s.start_t_s);
  j["duration_s"] = number(s.duration_s);
  j["repetitions"] = s.repetitions;
  j["score"] = s.score;
  j["score_max"] = s.score_max;
  j["patient"] = {{"id", info.patient_id.empty() ? json(nullptr) : json(info.patient_id)},
                  {"name", info.patient_name.empty() ? json(nullptr) : json(info.patient_name)}};
  j["date"] = info.date;
  // Every quantity's name ends in its unit (docs/conventions.md, "Names, units and frames");
  // the wrist and target positions are in G.
  j["units"] = {{"_m", "m"},
                {"_s", "s"},
                {"_deg", "degree"},
                {"_fraction", "share of the samples, 0..1"},
                {"score", "points"},
                {"score_max", "points"},
                {"points", "points"}};
  j["frames"] = {{"G", "the T-pose frame: origin at the shoulder joint centre, x to the person's right, y forward, "
                       "z up (tracker/include/armtracker/exercise/body_model.hpp)"},
                 {"positions", "G"}};
  j["range_of_motion"] = {
      {"movement", romMovementName(c.movement)},
      {"shoulder_flexion", angle(s.rom.flexion_max_deg, kNormalFlexionDeg)},
      {"shoulder_extension", angle(s.rom.extension_max_deg, kNormalExtensionDeg)},
      {"shoulder_abduction", angle(s.rom.abduction_max_deg, kNormalAbductionDeg)},
      {"shoulder_adduction", angle(s.rom.adduction_max_deg, std::nullopt)},
      {"elbow_flexion",
       {{"max_deg", number(s.rom.elbow_flexion_max_deg)},
        {"min_deg", number(s.rom.elbow_flexion_min_deg)},
        {"normal_deg", kNormalElbowFlexionDeg}}},
      {"elevation_max_deg", number(s.rom.elevation_max_deg)},
  };
  if (c.kind == ExerciseKind::kReach) {
    json targets = json::array();
    int touched = 0, missed = 0;
    for (const ReachTargetResult& r : s.targets) {
      touched += r.touched_t_s ? 1 : 0;
      missed += (r.ended_t_s && !r.touched_t_s) ? 1 : 0;
      targets.push_back({{"x_m", r.target.position_G_m.x()},
                         {"y_m", r.target.position_G_m.y()},
                         {"z_m", r.target.position_G_m.z()},
                         {"radius_m", r.target.radius_m},
                         {"shown_s", number(r.shown_t_s)},
                         {"reach_time_s", number(r.reachTime_s())},
                         {"touched_s", number(r.touched_t_s)},
                         {"points", r.points}});
    }
    j["reach"] = {{"touched", touched},
                  {"missed", missed},
                  {"time_limit_s", s.time_limit_s},
                  {"frame", "G"},
                  {"targets", targets}};
  }
  if (c.kind == ExerciseKind::kPathFollowing && s.path) {
    j["path"] = {{"shape", pathShapeName(c.shape)},
                 {"closed", s.path->closed},
                 {"length_m", s.path->length_m},
                 {"tolerance_m", s.tolerance_m},
                 {"rms_deviation_m", number(s.path_stats.rmsDeviation_m())},
                 {"max_deviation_m", number(s.path_stats.max_deviation_m)},
                 {"within_tolerance_fraction", number(s.path_stats.withinFraction())}};
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << j.dump(2) << '\n';
  out.flush();
  if (!out) throw ReportError(file.string() + ": cannot write the summary (" + std::strerror(errno) + ")");
}

}  // namespace armtracker::exercise_report
