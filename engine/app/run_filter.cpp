#include "run_filter.hpp"

#include <chrono>
#include <cstdio>

namespace armtracker::cli {

FilterRun runFilter(OrientationFilter& filter, const io::ImuRecording& recording) {
  FilterRun run;
  run.q_world_from_sensor.reserve(recording.samples.size());
  const auto start = std::chrono::steady_clock::now();
  for (const ImuSample& sample : recording.samples) {
    filter.update(sample);
    run.q_world_from_sensor.push_back(filter.orientation());
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void reportRejections(const char* what, const RejectionCounts& c) {
  if (c.bad_gyro + c.bad_accel + c.bad_mag + c.bad_time + c.gaps == 0) return;
  std::fprintf(stderr,
               "%s: rejected %llu gyro, %llu accel, %llu mag readings and %llu time stamps; %llu gaps; of %llu samples\n",
               what, static_cast<unsigned long long>(c.bad_gyro), static_cast<unsigned long long>(c.bad_accel),
               static_cast<unsigned long long>(c.bad_mag), static_cast<unsigned long long>(c.bad_time),
               static_cast<unsigned long long>(c.gaps), static_cast<unsigned long long>(c.samples));
}

}  // namespace armtracker::cli
