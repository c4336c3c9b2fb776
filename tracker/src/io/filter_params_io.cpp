#include <map>
#include <stdexcept>
#include <string>

#include "armtracker/io/filter_params_io.hpp"
#include "armtracker/io/key_value.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker {

namespace {

using FieldMap = std::map<std::string, double*, std::less<>>;

FieldMap fieldsOf(FilterConfig& c) {
  FieldMap f;
  auto& p = c.paper;
  f["paper.unscented.alpha"] = &p.unscented.alpha;
  f["paper.unscented.beta"] = &p.unscented.beta;
  f["paper.unscented.kappa"] = &p.unscented.kappa;
  f["paper.attitude_noise_rad_per_sqrt_s"] = &p.attitude_noise_rad_per_sqrt_s;
  f["paper.rate_noise_rad_s_per_sqrt_s"] = &p.rate_noise_rad_s_per_sqrt_s;
  f["paper.gyro_noise_rad_s"] = &p.gyro_noise_rad_s;
  f["paper.accel_noise_mps2"] = &p.accel_noise_mps2;
  f["paper.mag_noise_ut"] = &p.mag_noise_ut;
  f["paper.initial_attitude_std_rad"] = &p.initial_attitude_std_rad;
  f["paper.initial_rate_std_rad_s"] = &p.initial_rate_std_rad_s;
  auto& r = c.robust;
  f["robust.unscented.alpha"] = &r.unscented.alpha;
  f["robust.unscented.beta"] = &r.unscented.beta;
  f["robust.unscented.kappa"] = &r.unscented.kappa;
  f["robust.gyro_noise_rad_per_sqrt_s"] = &r.gyro_noise_rad_per_sqrt_s;
  f["robust.gyro_rate_noise_gain"] = &r.gyro_rate_noise_gain;
  f["robust.bias_walk_rad_s_per_sqrt_s"] = &r.bias_walk_rad_s_per_sqrt_s;
  f["robust.initial_attitude_std_rad"] = &r.initial_attitude_std_rad;
  f["robust.initial_bias_std_rad_s"] = &r.initial_bias_std_rad_s;
  f["robust.accel_lowpass_s"] = &r.accel_lowpass_s;
  f["robust.accel_direction_noise"] = &r.accel_direction_noise;
  f["robust.accel_norm_noise_gain"] = &r.accel_norm_noise_gain;
  f["robust.mag_noise_ut"] = &r.mag_noise_ut;
  f["robust.mag_model_error_ut"] = &r.mag_model_error_ut;
  f["robust.mag_hard_iron_memory_s"] = &r.mag_hard_iron_memory_s;
  f["robust.mag_initial_hard_iron_std_ut"] = &r.mag_initial_hard_iron_std_ut;
  f["robust.mag_fit_max_residual"] = &r.mag_fit_max_residual;
  f["robust.mag_candidate_std_ut"] = &r.mag_candidate_std_ut;
  f["robust.mag_turn_window_s"] = &r.mag_turn_window_s;
  f["robust.mag_turn_nis_threshold"] = &r.mag_turn_nis_threshold;
  f["robust.mag_heading_noise_rad"] = &r.mag_heading_noise_rad;
  f["robust.mag_norm_threshold"] = &r.mag_norm_threshold;
  f["robust.mag_dip_threshold_rad"] = &r.mag_dip_threshold_rad;
  f["robust.mag_test_lowpass_s"] = &r.mag_test_lowpass_s;
  f["robust.mag_settle_s"] = &r.mag_settle_s;
  f["robust.mag_new_field_s"] = &r.mag_new_field_s;
  f["robust.mag_new_field_min_rate_rad_s"] = &r.mag_new_field_min_rate_rad_s;
  f["robust.mag_nis_gate"] = &r.mag_nis_gate;
  f["robust.rest_gyro_threshold_rad_s"] = &r.rest_gyro_threshold_rad_s;
  f["robust.rest_accel_threshold_mps2"] = &r.rest_accel_threshold_mps2;
  f["robust.rest_min_duration_s"] = &r.rest_min_duration_s;
  f["robust.rest_lowpass_s"] = &r.rest_lowpass_s;
  f["robust.rest_bias_noise_rad_s"] = &r.rest_bias_noise_rad_s;
  f["madgwick.beta_rad_s"] = &c.madgwick.beta_rad_s;
  return f;
}

}  // namespace

namespace io {

void parseFilterParams(std::string_view text, std::string_view display_name, FilterConfig& config) {
  FilterConfig edited = config;
  const FieldMap fields = fieldsOf(edited);
  io::forEachKeyValue(text, display_name, [&](const io::KeyValueLine& line) -> std::string {
    const auto field = fields.find(line.key);
    if (field == fields.end()) return "unknown parameter '" + std::string(line.key) + "'";
    if (!io::parseNumber(line.value, *field->second)) {
      return "parameter '" + std::string(line.key) + "': '" + std::string(line.value) + "' is not a number";
    }
    return {};
  });
  // Validate as a whole so a bad value is reported with its field name and range.
  try {
    edited.paper.validate();
    edited.robust.validate();
    edited.madgwick.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string(display_name) + ": " + e.what());
  }
  config = edited;
}

std::string formatFilterParams(const FilterConfig& config, std::string_view comment) {
  std::string text;
  while (!comment.empty()) {
    const auto end = comment.find('\n');
    text += "# ";
    text += comment.substr(0, end);
    text += '\n';
    comment = end == std::string_view::npos ? std::string_view{} : comment.substr(end + 1);
  }
  FilterConfig copy = config;
  for (const auto& [key, value] : fieldsOf(copy)) {
    text += key;
    text += " = ";
    io::appendCsvNumber(text, *value);
    text += '\n';
  }
  return text;
}

void writeFilterParams(const std::filesystem::path& file, const FilterConfig& config, std::string_view comment) {
  io::writeTextFileAtomically(file, formatFilterParams(config, comment));
}

void loadFilterParams(const std::filesystem::path& file, FilterConfig& config) {
  parseFilterParams(io::readTextFile(file), file.string(), config);
}

}  // namespace io

}  // namespace armtracker
