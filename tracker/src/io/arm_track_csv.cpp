#include "armtracker/io/arm_track_csv.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

// 9 significant digits: ~1e-9 rad and nanometres, far below what the tracker resolves.
constexpr int kDigits = 9;

void writeArmTrackCsv(const std::filesystem::path& file, const ArmTrack& track, const ArmTrackCsvColumns& columns) {
  std::string text = "t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z";
  text += columns.attitude_std ? ",heading_std_deg,tilt_std_deg\n" : "\n";
  text.reserve(track.t_s.size() * 140);
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    appendCsvNumber(text, track.t_s[i]);
    const Eigen::Quaterniond& q = track.q_G_from_upperarm[i];
    for (const double c : {q.w(), q.x(), q.y(), q.z()}) appendCsvNumber(text += ',', c, kDigits);
    appendCsvNumber(text += ',', track.elbow_rad[i] * kDegPerRad, kDigits);
    for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', track.elbow_G_m[i](k), kDigits);
    for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', track.wrist_G_m[i](k), kDigits);
    if (columns.attitude_std) {
      const bool known = i < track.attitude_uncertainty.size() && track.attitude_uncertainty[i];
      const double nan = std::numeric_limits<double>::quiet_NaN();
      appendCsvNumber(text += ',', known ? headingStd_rad(*track.attitude_uncertainty[i]) * kDegPerRad : nan, kDigits);
      appendCsvNumber(text += ',', known ? tiltStd_rad(*track.attitude_uncertainty[i]) * kDegPerRad : nan, kDigits);
    }
    text += '\n';
  }
  writeTextFile(file, text);
}

}  // namespace armtracker::io
