#pragma once
// Sensor-model parameters from a file, for `armtracker simulate --sensor-params FILE`:
//   gyro_scale_error = 0.01        # any numeric field of SensorModelParams, by its name
//   gyro_quantise = 0              # the *_quantise flags take 0 or 1
//   mag_disturbance = 10 5 30 0 -20      # start s, duration s, added field in G (x y z µT); repeatable
//   mag_disturbance = 10 5 30 0 -20 1    # the same, rising and falling over 1 s (raised cosine)
//   mag_disturbance = 10 stays 0 20 0 2  # rises over 2 s from 10 s on and stays to the end
// A disturbance's duration runs from the start of its rise to the end of its fall, and its
// ramp (default 0, a step) is at most half of it (sensor_model.hpp, MagDisturbance).
// Unknown names, malformed numbers and out-of-range values stop with "FILE:LINE: …", an
// out-of-range disturbance as "FILE:LINE: mag_disturbance.FIELD = VALUE, expected …".
#include <filesystem>
#include <string_view>

#include "armtracker/sim/sensor_model.hpp"

namespace armtracker::io {

void parseSensorParams(std::string_view text, std::string_view display_name, sim::SensorModelParams& params);
void loadSensorParams(const std::filesystem::path& file, sim::SensorModelParams& params);

}  // namespace armtracker::io
