#include "armtracker/io/sensor_params_io.hpp"

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "armtracker/io/key_value.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

using sim::MagDisturbance;
using sim::SensorModelParams;

namespace {

std::map<std::string, double*, std::less<>> numericFields(SensorModelParams& p) {
  return {
      {"rate_hz", &p.rate_hz},
      {"mounting_error_deg", &p.mounting_error_deg},
      {"imu_lever_fraction", &p.imu_lever_fraction},
      {"imu_radial_offset_m", &p.imu_radial_offset_m},
      {"imu_contact_angle_deg", &p.imu_contact_angle_deg},
      {"gyro_noise_density_deg_s_rthz", &p.gyro_noise_density_deg_s_rthz},
      {"gyro_bias_random_walk_deg_s_rts", &p.gyro_bias_random_walk_deg_s_rts},
      {"gyro_turn_on_bias_deg_s", &p.gyro_turn_on_bias_deg_s},
      {"gyro_scale_error", &p.gyro_scale_error},
      {"gyro_misalignment_deg", &p.gyro_misalignment_deg},
      {"gyro_lsb_deg_s", &p.gyro_lsb_deg_s},
      {"gyro_range_deg_s", &p.gyro_range_deg_s},
      {"accel_noise_density_mps2_rthz", &p.accel_noise_density_mps2_rthz},
      {"accel_bias_random_walk_mps2_rts", &p.accel_bias_random_walk_mps2_rts},
      {"accel_turn_on_bias_mps2", &p.accel_turn_on_bias_mps2},
      {"accel_scale_error", &p.accel_scale_error},
      {"accel_misalignment_deg", &p.accel_misalignment_deg},
      {"accel_lsb_mps2", &p.accel_lsb_mps2},
      {"accel_range_mps2", &p.accel_range_mps2},
      {"mag_field_ut", &p.mag_field_ut},
      {"mag_dip_deg", &p.mag_dip_deg},
      {"mag_north_heading_deg", &p.mag_north_heading_deg},
      {"mag_hard_iron_ut", &p.mag_hard_iron_ut},
      {"mag_soft_iron", &p.mag_soft_iron},
      {"mag_noise_ut", &p.mag_noise_ut},
      {"mag_lsb_ut", &p.mag_lsb_ut},
      {"mag_range_ut", &p.mag_range_ut},
      {"pot_offset_counts", &p.pot_offset_counts},
      {"pot_gain_counts_per_rad", &p.pot_gain_counts_per_rad},
      {"pot_max_counts", &p.pot_max_counts},
      {"pot_nonlinearity_counts", &p.pot_nonlinearity_counts},
      {"pot_noise_counts", &p.pot_noise_counts},
      {"pot_axis_tilt_deg", &p.pot_axis_tilt_deg},
      {"pot_tilt_azimuth_deg", &p.pot_tilt_azimuth_deg},
  };
}

}  // namespace

void parseSensorParams(std::string_view text, std::string_view display_name, SensorModelParams& params) {
  SensorModelParams edited = params;
  const auto numbers = numericFields(edited);
  const std::map<std::string, bool*, std::less<>> flags = {
      {"gyro_quantise", &edited.gyro_quantise}, {"accel_quantise", &edited.accel_quantise}, {"mag_quantise", &edited.mag_quantise}};
  io::forEachKeyValue(text, display_name, [&](const io::KeyValueLine& line) -> std::string {
    const std::string key(line.key);
    if (const auto n = numbers.find(line.key); n != numbers.end()) {
      return io::parseNumber(line.value, *n->second) ? "" : key + ": '" + std::string(line.value) + "' is not a number";
    }
    if (const auto f = flags.find(line.key); f != flags.end()) {
      if (line.value != "0" && line.value != "1") return key + ": '" + std::string(line.value) + "', expected 0 or 1";
      *f->second = line.value == "1";
      return {};
    }
    if (line.key == "mag_disturbance") {
      std::istringstream fields{std::string(line.value)};
      std::vector<std::string> words;
      for (std::string word; fields >> word;) words.push_back(word);
      MagDisturbance d;
      const auto number = [&words](std::size_t i, double& value) { return io::parseNumber(words[i], value); };
      const bool stays = words.size() >= 2 && words[1] == "stays";
      if (stays) d.duration_s = MagDisturbance::kStays;
      if ((words.size() != 5 && words.size() != 6) || !number(0, d.start_s) || (!stays && !number(1, d.duration_s)) ||
          !number(2, d.field_G_ut.x()) || !number(3, d.field_G_ut.y()) || !number(4, d.field_G_ut.z()) ||
          (words.size() == 6 && !number(5, d.ramp_s))) {
        return "mag_disturbance: '" + std::string(line.value) +
               "', expected 'start_s duration_s|stays x y z [ramp_s]' (s, s, µT in G, s)";
      }
      try {
        d.validate("mag_disturbance");
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
      edited.mag_disturbances.push_back(d);
      return {};
    }
    return "unknown sensor parameter '" + key + "'";
  });
  try {
    edited.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string(display_name) + ": " + e.what());
  }
  params = edited;
}

void loadSensorParams(const std::filesystem::path& file, SensorModelParams& params) {
  parseSensorParams(io::readTextFile(file), file.string(), params);
}

}  // namespace armtracker::io
