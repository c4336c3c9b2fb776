#pragma once
// Whole-arm tracking from a recording: orientation filter + elbow angle + kinematics
// (eqs. (5)–(8)) per sample, and the errors against a recording's truth.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include <optional>

#include "armtracker/calibration/lever_arm.hpp"
#include "armtracker/calibration/magnetometer.hpp"
#include "armtracker/calibration/potentiometer.hpp"
#include "armtracker/filter/filter_factory.hpp"
#include "armtracker/io/arm_recording.hpp"
#include "armtracker/kinematics/arm_kinematics.hpp"

namespace armtracker {

struct ArmTrackingParams {
  ArmGeometry geometry{};
  // kTPose: the paper's frame G (the arm's frame in the initial T-pose); kAccMag: ENU.
  InitMode init = InitMode::kTPose;
  std::string filter_name = "robust";
  FilterConfig filters{};
  // Potentiometer counts → elbow flexion, used when the recording has no elbow_deg. The
  // default is the two-point calibration of the simulated potentiometer's nominal part
  // (300 counts extended, 391 counts/rad).
  calibration::PotentiometerCalibration pot{300.0, 1.0 / 391.0};
  // With kTPose: the first seconds are the still T-pose. Its mean gravity direction gives the
  // IMU's tilt on the arm (a strap never sits exactly along the bone), which is removed so
  // that G is level with z up, as the paper's Fig. 1 draws it; 0 leaves the IMU frame as G.
  double tpose_alignment_s = 2.5;
  // With the T-pose alignment: also turn G about its vertical so that x runs along the bone
  // as the accelerometer's lever arm shows it over the whole recording (lever_arm.hpp), by
  // as much as the fit's confidence allows. false keeps the T-pose's tilt alignment alone.
  bool lever_arm_alignment = true;
  calibration::LeverArmParams lever_arm{};
  // Sensor corrections the calibration wizard measured (calibration/profile.hpp), applied to
  // every sample before the filter: the gyro bias (rad/s, sensor frame) is subtracted, the
  // magnetometer's hard and soft iron removed. Unset (default): the readings go in as they are.
  std::optional<Eigen::Vector3d> gyro_bias_sensor_rad_s;
  std::optional<calibration::MagCalibration> magnetometer;
  void validate() const;
};

struct ArmTrack {
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> q_G_from_upperarm;
  std::vector<double> elbow_rad;
  std::vector<Eigen::Vector3d> elbow_G_m;
  std::vector<Eigen::Vector3d> wrist_G_m;
  // The lever-arm fit, when the alignment asked for one.
  std::optional<calibration::LeverArmFit> lever_arm;
};

// The sample with params' sensor corrections applied (the same sample when none is set).
ImuSample calibratedSample(const ImuSample& sample, const ArmTrackingParams& params);

// Throws std::invalid_argument if the recording has neither elbow_deg nor pot_raw.
ArmTrack trackRecording(const io::ArmRecording& recording, const ArmTrackingParams& params);

struct ArmErrors {
  double elbow_rmse_m = 0.0;
  double wrist_rmse_m = 0.0;
  double orientation_rmse_deg = 0.0;  // geodesic angle of the upper-arm orientation
  double elbow_angle_rmse_deg = 0.0;
  std::size_t samples = 0;
};

// Over every sample with truth. Throws std::invalid_argument if the recording has no truth.
ArmErrors armErrors(const ArmTrack& track, const io::ArmRecording& recording);

}  // namespace armtracker
