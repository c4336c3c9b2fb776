#include "armtracker/io/arm_track_csv.hpp"

#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {


// 9 significant digits: ~1e-9 rad and nanometres, far below what the tracker resolves.
constexpr int kDigits = 9;

void writeArmTrackCsv(const std::filesystem::path& file, const ArmTrack& track) {
  std::string text = "t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z\n";
  text.reserve(track.t_s.size() * 140);
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    appendCsvNumber(text, track.t_s[i]);
    const Eigen::Quaterniond& q = track.q_G_from_upperarm[i];
    for (const double c : {q.w(), q.x(), q.y(), q.z()}) appendCsvNumber(text += ',', c, kDigits);
    appendCsvNumber(text += ',', track.elbow_rad[i] * kDegPerRad, kDigits);
    for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', track.elbow_G_m[i](k), kDigits);
    for (int k = 0; k < 3; ++k) appendCsvNumber(text += ',', track.wrist_G_m[i](k), kDigits);
    text += '\n';
  }
  writeTextFile(file, text);
}

}  // namespace armtracker::io
