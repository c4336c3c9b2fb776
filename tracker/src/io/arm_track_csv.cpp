#include "armtracker/io/arm_track_csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "armtracker/conventions.hpp"
#include "armtracker/io/text_file.hpp"

namespace armtracker::io {

namespace {
void appendNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char field[32];
  const auto written = std::to_chars(field, field + sizeof field, value, std::chars_format::general, 9);
  out.append(field, written.ptr);
}
}  // namespace

void writeArmTrackCsv(const std::filesystem::path& file, const ArmTrack& track) {
  std::string text = "t,q_w,q_x,q_y,q_z,elbow_deg,elbow_x,elbow_y,elbow_z,wrist_x,wrist_y,wrist_z\n";
  text.reserve(track.t_s.size() * 140);
  for (std::size_t i = 0; i < track.t_s.size(); ++i) {
    char t_field[32];
    text.append(t_field, std::to_chars(t_field, t_field + sizeof t_field, track.t_s[i]).ptr);
    const Eigen::Quaterniond& q = track.q_G_from_upperarm[i];
    for (const double c : {q.w(), q.x(), q.y(), q.z()}) appendNumber(text += ',', c);
    appendNumber(text += ',', track.elbow_rad[i] * kDegPerRad);
    for (int k = 0; k < 3; ++k) appendNumber(text += ',', track.elbow_G_m[i](k));
    for (int k = 0; k < 3; ++k) appendNumber(text += ',', track.wrist_G_m[i](k));
    text += '\n';
  }
  writeTextFile(file, text);
}

}  // namespace armtracker::io
