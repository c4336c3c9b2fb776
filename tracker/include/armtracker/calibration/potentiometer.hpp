#pragma once
// Two-point calibration of the elbow potentiometer: ADC counts at full extension (0°) and at
// a known flexion (default 90°) give the linear map counts → elbow angle. A single-turn
// potentiometer's wiper voltage is linear in its shaft angle (within its linearity spec), and
// the holder's joint axis is aligned with the elbow's (paper, §III.A), so two points suffice.
//
// The Wixel's CC2511 ADC gives 12-bit two's-complement results; a single-ended input is never
// negative, so readings span 0–2047 (Pololu Wixel SDK, adc.h: adcRead() "returns a number
// between 0 and 2047").
#include <cstddef>

namespace armtracker::calibration {

struct PotentiometerParams {
  // Largest valid ADC reading, counts. Default 2047 (see above). Range (0, ∞).
  double max_counts = 2047.0;
  // Smallest |flexed − extended|, counts. Below it the two readings are too close for the
  // ADC's noise (a few counts) to leave the slope accurate, or the holder slipped instead of
  // turning. Default 50 counts (over 90° that is ~1.8°/count, 1 count of noise ~2 %).
  // Range (0, max_counts].
  double min_span_counts = 50.0;
  // Elbow flexion at the second calibration reading, degrees. Default 90. Range (0, 180].
  double flexed_angle_deg = 90.0;
};

// elbow_angle_rad = (counts − offset_counts) · rad_per_count. The slope is negative when the
// potentiometer is mounted so that its counts fall as the elbow flexes.
struct PotentiometerCalibration {
  double offset_counts = 0.0;   // reading at full extension (0 rad)
  double rad_per_count = 0.0;   // 0 = uncalibrated
};

enum class PotentiometerStatus {
  kOk,
  kInvalidParams,     // a PotentiometerParams field is outside its range
  kCountsOutOfRange,  // a reading is non-finite, negative or above max_counts
  kSpanTooSmall,      // |flexed − extended| < min_span_counts: "flex the elbow further and repeat"
};

struct PotentiometerResult {
  PotentiometerStatus status = PotentiometerStatus::kInvalidParams;
  PotentiometerCalibration calibration = {};  // valid only with kOk
};

// extended_counts / flexed_counts: readings (typically means of a still window) at 0° and at
// params.flexed_angle_deg.
PotentiometerResult calibratePotentiometer(double extended_counts, double flexed_counts,
                                           const PotentiometerParams& params = {});

// The map and its inverse. Linear, so they extrapolate: range checks on live readings belong
// to the caller.
double elbowAngle_rad(const PotentiometerCalibration& calibration, double counts);
double potentiometerCounts(const PotentiometerCalibration& calibration, double elbow_angle_rad);

}  // namespace armtracker::calibration
