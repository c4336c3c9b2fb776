#include "armtracker/pipeline/record_row.hpp"

namespace armtracker::pipeline {

io::RecordRow recordRow(const ArmState& state, const RawSample& sample) {
  io::RecordRow row;
  row.t_s = sample.imu.t_s;
  row.gyro_sensor_rad_s = sample.imu.gyro_sensor_rad_s;
  row.accel_sensor_mps2 = sample.imu.accel_sensor_mps2;
  row.mag_sensor_ut = sample.imu.mag_sensor_ut;
  row.pot_counts = sample.pot_counts;
  row.elbow_measured_rad = sample.elbow_rad;
  row.est_q_G_from_upperarm = state.q_G_from_upperarm;
  row.est_elbow_rad = state.elbow_rad;
  row.est_elbow_G_m = state.elbow_G_m;
  row.est_wrist_G_m = state.wrist_G_m;
  row.status = static_cast<int>(state.status);
  row.yaw_reset = state.yaw_reset;
  return row;
}

}  // namespace armtracker::pipeline
