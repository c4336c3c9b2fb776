#include "armtracker/calibration/potentiometer.hpp"

#include <cmath>

#include "armtracker/conventions.hpp"

namespace armtracker::calibration {

namespace {

bool paramsValid(const PotentiometerParams& params) {
  return std::isfinite(params.max_counts) && params.max_counts > 0.0 && std::isfinite(params.min_span_counts) &&
         params.min_span_counts > 0.0 && params.min_span_counts <= params.max_counts &&
         std::isfinite(params.flexed_angle_deg) && params.flexed_angle_deg > 0.0 && params.flexed_angle_deg <= 180.0;
}

bool countsInRange(double counts, const PotentiometerParams& params) {
  return std::isfinite(counts) && counts >= 0.0 && counts <= params.max_counts;
}

}  // namespace

PotentiometerResult calibratePotentiometer(double extended_counts, double flexed_counts,
                                           const PotentiometerParams& params) {
  PotentiometerResult result;
  if (!paramsValid(params)) {
    result.status = PotentiometerStatus::kInvalidParams;
    return result;
  }
  if (!countsInRange(extended_counts, params) || !countsInRange(flexed_counts, params)) {
    result.status = PotentiometerStatus::kCountsOutOfRange;
    return result;
  }
  const double span_counts = flexed_counts - extended_counts;
  if (std::abs(span_counts) < params.min_span_counts) {
    result.status = PotentiometerStatus::kSpanTooSmall;
    return result;
  }
  result.calibration.offset_counts = extended_counts;
  result.calibration.rad_per_count = params.flexed_angle_deg * kRadPerDeg / span_counts;
  result.status = PotentiometerStatus::kOk;
  return result;
}

double elbowAngle_rad(const PotentiometerCalibration& calibration, double counts) {
  return (counts - calibration.offset_counts) * calibration.rad_per_count;
}

double potentiometerCounts(const PotentiometerCalibration& calibration, double elbow_angle_rad) {
  return calibration.offset_counts + elbow_angle_rad / calibration.rad_per_count;
}

}  // namespace armtracker::calibration
