#pragma once
// The linear Kalman correction RobustUkf's heading and rest updates share (robust_ukf.cpp,
// robust_ukf_mag.cpp). Private to the filter: not an installed header.
#include "armtracker/filter/robust_ukf.hpp"

namespace armtracker::robust_ukf_detail {

using ukf::Mat;
using ukf::Vec;

// A linear correction with measurement matrix H, residual ν and noise R, whose optimal gain
// is projected by G: K = G K_opt (a Schmidt "consider" update when G removes directions of
// the state this measurement must not move). The covariance uses
// P' = P − K H P − P Hᵀ Kᵀ + K S Kᵀ, which equals the Joseph form for any gain, so it stays
// right for the suboptimal one. Returns the NIS; applies nothing if NIS > nis_gate.
template <int M>
inline double linearCorrection(RobustUkfModel::State& x, Mat<6, 6>& P, const Mat<M, 6>& H, const Vec<M>& residual,
                        const Mat<M, M>& R, const Mat<6, 6>& G, double nis_gate, bool* accepted) {
  *accepted = false;
  const Mat<6, M> PHt = P * H.transpose();
  const Mat<M, M> S = H * PHt + R;
  if (!ukf::isPositiveDefinite<M>(S)) return 0.0;
  const Mat<M, M> S_inverse = S.inverse();
  const double nis = residual.dot(S_inverse * residual);
  if (nis > nis_gate) return nis;
  const Mat<6, M> K = G * (PHt * S_inverse);
  x = RobustUkfModel::normalize(RobustUkfModel::retract(x, K * residual));
  const Mat<6, M> KS = K * S;
  P.noalias() -= K * PHt.transpose();
  P.noalias() -= PHt * K.transpose();
  P.noalias() += KS * K.transpose();  // symmetric up to rounding; predict re-symmetrizes
  *accepted = true;
  return nis;
}

}  // namespace armtracker::robust_ukf_detail
