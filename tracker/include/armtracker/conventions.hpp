#pragma once
// The project's conventions, stated once. Every other file follows them.
//
// Quaternions
//   - Hamilton product, active rotations: rotating v by q is q ⊗ [0 v] ⊗ q*.
//   - Names read target_from_source: q_world_from_sensor maps a vector given in the sensor
//     frame into the world frame, so chains compose visibly:
//       q_world_from_forearm = q_world_from_upperarm * q_upperarm_from_forearm.
//   - Order (w, x, y, z) in files, on the wire and in the command line. Eigen stores
//     coeffs() as (x, y, z, w); always build quaternions with the Quaterniond(w, x, y, z)
//     constructor, never from coeffs().
//   - q and -q are the same rotation: compare rotations by angle, never component-wise.
//
// World frames
//   - ENU: x east, y (magnetic) north, z up. The orientation filters' absolute frame when
//     initialised from accelerometer + magnetometer.
//   - G (paper, Fig. 1): the IMU frame during the initial T-pose. With T-pose
//     initialisation q_G_from_sensor starts at identity.
//
// Sensor readings
//   - Gyroscope: angular rate of the sensor w.r.t. inertial space, in the sensor frame, rad/s.
//   - Accelerometer: specific force in the sensor frame, m/s²; at rest it reads +g "up"
//     (≈ +9.81 on z when lying flat).
//   - Magnetometer: field in the sensor frame; µT in recordings (only its direction and its
//     norm relative to a reference matter to the filters).
//
// Units: radians inside every computation; degrees only in params, UI and files.

namespace armtracker {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;
// Standard gravity (CGPM 1901), m/s².
inline constexpr double kStandardGravityMps2 = 9.80665;

}  // namespace armtracker
