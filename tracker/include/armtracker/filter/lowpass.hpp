#pragma once
// Low-pass filters for vectors, with coefficients set from the sample period.
#include <Eigen/Core>
#include <cmath>

#include "armtracker/conventions.hpp"

namespace armtracker {

// Gain of one step of a first-order low-pass with time constant tau_s after dt_s: y += k (x − y).
// (Exact for the sample-and-hold input of any dt; tau_s = 0 passes the input through.)
constexpr double firstOrderLowpassGain(double dt_s, double tau_s) { return dt_s / (tau_s + dt_s); }

// Second-order Butterworth low-pass (bilinear transform, direct form II transposed) on a
// 3-vector, with the cutoff VQF uses for a time constant τ: f_c = √2 / (2π τ) (Laidig & Seel
// 2023, §3.2). Its −40 dB/decade roll-off removes the linear acceleration of a motion far
// better than a first-order filter with the same delay.
class ButterworthLowpass3 {
 public:
  void setTimeConstant(double tau_s, double sample_period_s) {
    const double fc_hz = std::sqrt(2.0) / (2.0 * kPi * tau_s);
    const double k = std::tan(kPi * fc_hz * sample_period_s);
    const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
    b0_ = k * k * norm;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (k * k - 1.0) * norm;
    a2_ = (1.0 - std::sqrt(2.0) * k + k * k) * norm;
    period_s_ = sample_period_s;
  }
  double samplePeriod_s() const { return period_s_; }
  // Starts in steady state at `value` (no transient from zero).
  void resetTo(const Eigen::Vector3d& value) {
    s2_ = (b2_ - a2_) * value;
    s1_ = (b1_ - a1_) * value + s2_;
    output_ = value;
  }
  const Eigen::Vector3d& step(const Eigen::Vector3d& x) {
    output_ = b0_ * x + s1_;
    s1_ = b1_ * x - a1_ * output_ + s2_;
    s2_ = b2_ * x - a2_ * output_;
    return output_;
  }
  const Eigen::Vector3d& output() const { return output_; }

 private:
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double period_s_ = 0.0;
  Eigen::Vector3d s1_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d s2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d output_ = Eigen::Vector3d::Zero();
};

}  // namespace armtracker
