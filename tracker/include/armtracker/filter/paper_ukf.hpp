#pragma once
// The paper's orientation filter (Section II.A), as written: state x = [q_u, ω], measurement
// z = [ω_z, a, b], process (3) and measurement (4), with g0 and b0 the reference gravity and
// field. It has no bias state, no gating and lets the magnetometer act on all three axes —
// the weak points the paper reports in Section IV. Kept to compare against (`--filter paper`).
//
// Convention note. Eq. (4) reads a = q* ⊗ g0 ⊗ q, so q maps sensor vectors into G
// (q = q_world_from_sensor, Hamilton). The gyroscope measures ω in the sensor frame (eq. (4),
// first row: h = ω), so the increment of eq. (3) acts on the sensor side:
// q_t = q_{t-1} ⊗ exp(ω Δt). The paper prints the increment on the left, which is the same
// product in the JPL order; in Hamilton's order that would integrate a world-frame rate.
//
// Per sample: predict (eq. (3)) over the stamp's dt, then one joint correction with the usable
// rows of z (eq. (4)); rows whose sensor reading was rejected are left out.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/filter/unscented.hpp"

namespace armtracker {

struct PaperUkfParams {
  ukf::UnscentedParams unscented{};  // α, β, κ of the scaled unscented transform
  // Process noise v_t (eq. (1)), continuous densities: Q = σ² Δt per axis.
  double attitude_noise_rad_per_sqrt_s = 0.01;    // on q; > 0
  double rate_noise_rad_s_per_sqrt_s = 5.0;       // ω random walk ("medium accelerations"); > 0
  // Measurement noise w_t (eq. (2)), standard deviations per axis. The paper gives no
  // values; these are the best of a coarse grid on the BROAD trials (docs/filters-and-results.md), so that the
  // comparison with the default filter is fair. The large ones stand for what eq. (4) does
  // not model: linear acceleration and magnetic disturbances.
  double gyro_noise_rad_s = 0.02;   // > 0
  double accel_noise_mps2 = 4.0;    // > 0
  double mag_noise_ut = 30.0;       // > 0; in the magnetometer's unit (µT here)
  // Initial uncertainty.
  double initial_attitude_std_rad = 0.2;  // > 0
  double initial_rate_std_rad_s = 0.5;    // > 0
  InitMode init_mode = InitMode::kAccMag;
  SensorLimits limits{};
  SampleClockParams clock{};

  // Throws std::invalid_argument naming the field, its value and the valid range.
  void validate() const;
};

// The manifold SO(3) × R³ with a left (world-frame) perturbation of the attitude.
struct PaperUkfModel {
  struct State {
    Eigen::Quaterniond q_world_from_sensor = Eigen::Quaterniond::Identity();
    Eigen::Vector3d rate_sensor_rad_s = Eigen::Vector3d::Zero();
  };
  static constexpr int kDim = 6;
  // x ⊕ δ = (exp(δθ) ⊗ q, second + δ₂); not renormalised (see normalize).
  static State retract(const State& x, const ukf::Vec<6>& delta);
  static State normalize(const State& x) { return {x.q_world_from_sensor.normalized(), x.rate_sensor_rad_s}; }
  static ukf::Vec<6> localCoordinates(const State& x, const State& y);
};

struct PaperUkfState {
  PaperUkfModel::State x{};
  ukf::Mat<6, 6> covariance = ukf::Mat<6, 6>::Identity();
  Eigen::Vector3d gravity_world_mps2 = Eigen::Vector3d::Zero();  // g0
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();         // b0
  bool initialized = false;
  SampleClock clock{};
  RejectionCounts rejections{};
  std::uint64_t covariance_repairs = 0;
};

struct PaperUkfDiagnostics {
  int measured_rows = 0;   // 0, 3, 6 or 9 rows of z used in the last correction
  double nis = 0.0;        // normalised innovation squared of the last correction
  bool covariance_repaired = false;
};

class PaperUkf final : public OrientationFilter {
 public:
  explicit PaperUkf(const PaperUkfParams& params = {});
  void update(const ImuSample& sample) override;
  Eigen::Quaterniond orientation() const override { return state_.x.q_world_from_sensor; }
  bool initialized() const override { return state_.initialized; }
  const RejectionCounts& rejections() const override { return state_.rejections; }
  void reset() override;
  // Its δθ is the same left perturbation in the world that orientation() maps into.
  std::optional<Eigen::Matrix3d> attitudeCovariance() const override {
    if (!state_.initialized) return std::nullopt;
    return state_.covariance.topLeftCorner<3, 3>();
  }

  const PaperUkfParams& params() const { return params_; }
  const PaperUkfState& state() const { return state_; }
  void setState(const PaperUkfState& state) { state_ = state; }
  const PaperUkfDiagnostics& diagnostics() const { return diagnostics_; }

 private:
  void initialize(const ImuSample& sample);
  void predict(double dt_s);
  template <int M, class Measure>
  void correct(Measure&& h, const ukf::Vec<M>& z, const ukf::Vec<M>& noise_std);

  PaperUkfParams params_;
  ukf::SigmaWeights<6> weights_;
  PaperUkfState state_;
  PaperUkfDiagnostics diagnostics_;
};

}  // namespace armtracker
