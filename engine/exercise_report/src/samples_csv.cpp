#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "armtracker/exercise_report/report.hpp"

namespace armtracker::exercise_report {

void writeSamplesCsv(const std::filesystem::path& file, const std::vector<exercise::ExerciseSampleRecord>& samples) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.c_str(), "wb"), std::fclose);
  if (!out) throw ReportError(file.string() + ": cannot create the samples CSV (" + std::strerror(errno) + ")");
  for (std::size_t i = 0; i < kSampleColumns.size(); ++i) {
    std::fprintf(out.get(), "%s%s", i ? "," : "", kSampleColumns[i].c_str());
  }
  std::fputc('\n', out.get());
  // %.9g keeps 1e-9 of a metre and a degree; printf writes NaN as "nan", which CsvTable reads.
  for (const auto& r : samples) {
    std::fprintf(out.get(), "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d\n", r.t_s,
                 r.plane_of_elevation_deg, r.elevation_deg, r.axial_rotation_deg, r.elbow_flexion_deg,
                 r.flexion_extension_deg, r.abduction_adduction_deg, r.wrist_G_m.x(), r.wrist_G_m.y(), r.wrist_G_m.z(),
                 r.deviation_m, r.repetitions, r.score);
  }
  if (std::fflush(out.get()) != 0 || std::ferror(out.get())) {
    throw ReportError(file.string() + ": cannot write the samples CSV (" + std::strerror(errno) + ")");
  }
}

}  // namespace armtracker::exercise_report
