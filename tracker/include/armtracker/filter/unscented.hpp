#pragma once
// A generic unscented Kalman filter on a manifold (after UKF-M, Brossard et al. 2020).
//
// The model supplies:
//   using State = ...;                       // a point on the manifold
//   static constexpr int kDim = N;            // tangent-space dimension
//   static State retract(const State&, const Vector<N>&);          // x ⊕ δ
//   static Vector<N> localCoordinates(const State& x, const State& y);  // y ⊖ x
//   static State normalize(const State&);     // back onto the manifold after rounding
// and the caller passes the process f(x) and measurement h(x) as callables. Sigma points are
// drawn in the tangent space at the mean, so a quaternion stays on the unit sphere and its
// mean is a proper (iterated, intrinsic) mean — never an additive transform on four
// components followed by renormalisation.
//
// Scaled unscented transform (Wan & van der Merwe 2000): λ = α²(N + κ) − N,
//   Wm0 = λ/(N+λ), Wc0 = Wm0 + 1 − α² + β, Wi = 1/(2(N+λ)).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace armtracker::ukf {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int R, int C>
using Mat = Eigen::Matrix<double, R, C>;

struct UnscentedParams {
  double alpha = 1e-3;  // sigma-point spread; (0, 1]
  double beta = 2.0;    // prior knowledge of the distribution (2 is optimal for Gaussians); ≥ 0
  double kappa = 0.0;   // secondary scaling; N + κ > 0
};

template <int N>
struct SigmaWeights {
  double mean0 = 0.0;
  double cov0 = 0.0;
  double other = 0.0;  // weight of each of the 2N non-central points (mean and covariance)
  double spread = 0.0; // √(N + λ): sigma points sit at ±spread · columns of chol(P)

  static SigmaWeights make(const UnscentedParams& p) {
    SigmaWeights w;
    const double lambda = p.alpha * p.alpha * (N + p.kappa) - N;
    w.mean0 = lambda / (N + lambda);
    w.cov0 = w.mean0 + 1.0 - p.alpha * p.alpha + p.beta;
    w.other = 1.0 / (2.0 * (N + lambda));
    w.spread = std::sqrt(N + lambda);
    return w;
  }
};

// The lower Cholesky factor L of P = L Lᵀ; false unless P is positive definite (a NaN
// fails too). Closed form for N = 1 and 3, the sizes of the hot path; Eigen's LLT otherwise.
template <int N>
bool choleskyLower(const Mat<N, N>& P, Mat<N, N>& L) {
  if constexpr (N == 1) {
    if (!(P(0, 0) > 0.0)) return false;
    L(0, 0) = std::sqrt(P(0, 0));
    return true;
  } else if constexpr (N == 3) {
    if (!(P(0, 0) > 0.0)) return false;
    const double l00 = std::sqrt(P(0, 0));
    const double l10 = P(1, 0) / l00;
    const double l20 = P(2, 0) / l00;
    const double d11 = P(1, 1) - l10 * l10;
    if (!(d11 > 0.0)) return false;
    const double l11 = std::sqrt(d11);
    const double l21 = (P(2, 1) - l20 * l10) / l11;
    const double d22 = P(2, 2) - l20 * l20 - l21 * l21;
    if (!(d22 > 0.0)) return false;
    L << l00, 0.0, 0.0, l10, l11, 0.0, l20, l21, std::sqrt(d22);
    return true;
  } else {
    Eigen::LLT<Mat<N, N>> llt(P);
    if (llt.info() != Eigen::Success) return false;
    L = llt.matrixL();
    return true;
  }
}

template <int N>
bool isPositiveDefinite(const Mat<N, N>& P) {
  Mat<N, N> L;
  return choleskyLower<N>(P, L);
}

// The 2N tangent offsets ±spread·L_i with P = L Lᵀ. Returns false if P is not positive
// definite (the caller records it and repairs P).
template <int N>
bool sigmaOffsets(const Mat<N, N>& P, double spread, Mat<N, 2 * N>& offsets) {
  Mat<N, N> L;
  if (!choleskyLower<N>(P, L)) return false;
  offsets.template leftCols<N>() = spread * L;
  offsets.template rightCols<N>() = -spread * L;
  return true;
}

// Intrinsic weighted mean of points on the manifold: Gauss–Newton in the tangent space,
// started at `guess` (the image of the central sigma point). Also returns each point's
// tangent deviation from the mean, which the covariance needs. Each iteration shrinks the
// step by about the squared sigma spread (≪ 1), so the loop stops once a step is below
// 1e-6: what remains is orders of magnitude below the filter's resolution, and the
// deviations of that iteration, shifted by its step, are exact to O(|step|·|deviation|).
template <class Model, std::size_t K>
typename Model::State manifoldMean(const std::array<typename Model::State, K>& points,
                                   const SigmaWeights<Model::kDim>& w, const typename Model::State& guess,
                                   std::array<Vec<Model::kDim>, K>& deviations) {
  typename Model::State mean = guess;
  for (int iteration = 0; iteration < 8; ++iteration) {
    for (std::size_t i = 0; i < K; ++i) deviations[i] = Model::localCoordinates(mean, points[i]);
    Vec<Model::kDim> step = w.mean0 * deviations[0];
    for (std::size_t i = 1; i < K; ++i) step += w.other * deviations[i];
    mean = Model::retract(mean, step);
    for (auto& d : deviations) d -= step;
    if (step.squaredNorm() < 1e-12) break;
  }
  return mean;
}

template <int N>
void symmetrize(Mat<N, N>& P) {
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace armtracker::ukf

namespace armtracker::ukf {

// Unscented prediction x ← f(x) with additive tangent-space process noise Q. Returns false
// (and leaves x, P untouched) if P was not positive definite.
template <class Model, class Process>
bool predict(typename Model::State& x, Mat<Model::kDim, Model::kDim>& P, const SigmaWeights<Model::kDim>& w,
             Process&& f, const Mat<Model::kDim, Model::kDim>& Q) {
  constexpr int N = Model::kDim;
  Mat<N, 2 * N> offsets;
  if (!sigmaOffsets<N>(P, w.spread, offsets)) return false;
  // Model::retract need not renormalise (sigma points are temporaries); the mean is
  // renormalised by Model::normalize once.
  std::array<typename Model::State, 2 * N + 1> propagated;
  propagated[0] = f(x);
  for (int i = 0; i < 2 * N; ++i) propagated[i + 1] = f(Model::retract(x, offsets.col(i)));
  std::array<Vec<N>, 2 * N + 1> deviations;
  const typename Model::State mean = manifoldMean<Model>(propagated, w, propagated[0], deviations);
  Mat<N, N> cov = Q;
  cov.noalias() += w.cov0 * deviations[0] * deviations[0].transpose();
  for (int i = 1; i <= 2 * N; ++i) cov.noalias() += w.other * deviations[i] * deviations[i].transpose();
  symmetrize<N>(cov);
  x = Model::normalize(mean);
  P = cov;
  return true;
}

// The predicted measurement and its statistics for one correction.
template <int N, int M>
struct Innovation {
  Vec<M> residual = Vec<M>::Zero();          // z − ẑ
  Mat<M, M> covariance = Mat<M, M>::Zero();  // S = Pzz + R
  Mat<N, M> cross = Mat<N, M>::Zero();       // Pxz
  Mat<N, M> gain = Mat<N, M>::Zero();        // K = Pxz S⁻¹
  double nis = 0.0;                          // normalised innovation squared νᵀ S⁻¹ ν ~ χ²(M)
  bool valid = false;                        // false if P or S was not positive definite
};

// NIS and gain from residual, S and Pxz; valid only if S is positive definite. S⁻¹ in closed
// form for the small fixed sizes used here (Eigen's cofactor inverse, far cheaper than
// blocked triangular solves); the Cholesky factor only tests definiteness.
template <int N, int M>
void finishInnovation(Innovation<N, M>& out) {
  if (!isPositiveDefinite<M>(out.covariance)) return;
  const Mat<M, M> s_inverse = out.covariance.inverse();
  out.nis = out.residual.dot(s_inverse * out.residual);
  out.gain.noalias() = out.cross * s_inverse;
  out.valid = true;
}

// Unscented measurement prediction for z = h(x) + r, r ~ N(0, R). The residual is z − ẑ.
template <class Model, int M, class Measure>
Innovation<Model::kDim, M> innovate(const typename Model::State& x, const Mat<Model::kDim, Model::kDim>& P,
                                    const SigmaWeights<Model::kDim>& w, Measure&& h, const Vec<M>& z,
                                    const Mat<M, M>& R) {
  constexpr int N = Model::kDim;
  Innovation<N, M> out;
  Mat<N, 2 * N> offsets;
  if (!sigmaOffsets<N>(P, w.spread, offsets)) return out;
  std::array<Vec<M>, 2 * N + 1> predicted;
  predicted[0] = h(x);
  for (int i = 0; i < 2 * N; ++i) predicted[i + 1] = h(Model::retract(x, offsets.col(i)));
  Vec<M> z_mean = w.mean0 * predicted[0];
  for (int i = 1; i <= 2 * N; ++i) z_mean += w.other * predicted[i];
  out.covariance = R;
  for (int i = 0; i <= 2 * N; ++i) {
    const Vec<M> dz = predicted[i] - z_mean;
    const double weight = i == 0 ? w.cov0 : w.other;
    out.covariance.noalias() += weight * dz * dz.transpose();
    // The tangent offset of sigma point i from the mean is exactly offsets.col(i - 1)
    // (localCoordinates(x, retract(x, δ)) = δ), and 0 for the central point.
    if (i > 0) out.cross.noalias() += weight * offsets.col(i - 1) * dz.transpose();
  }
  out.residual = z - z_mean;
  finishInnovation(out);
  return out;
}

// The same, for a measurement that depends only on the first K tangent coordinates (the
// attitude, say, and not the gyro bias): the unscented transform runs on that K-dimensional
// marginal (2K + 1 points drawn from P_kk, with weights made for dimension K), and the rest
// of the state's cross-covariance follows by linear regression on those coordinates,
// P_rz = P_rk P_kk⁻¹ P_kz — exact for a Gaussian state, whose rest is linear in the first
// K coordinates plus independent noise. `h` sees states retracted in those K coordinates only.
template <class Model, int K, int M, class Measure>
Innovation<Model::kDim, M> innovateMarginal(const typename Model::State& x, const Mat<Model::kDim, Model::kDim>& P,
                                            const SigmaWeights<K>& w, Measure&& h, const Vec<M>& z,
                                            const Mat<M, M>& R) {
  constexpr int N = Model::kDim;
  static_assert(K < N, "a marginal of fewer coordinates than the state");
  Innovation<N, M> out;
  const Mat<K, K> P_kk = P.template topLeftCorner<K, K>();
  Mat<K, 2 * K> offsets;
  if (!sigmaOffsets<K>(P_kk, w.spread, offsets)) return out;
  std::array<Vec<M>, 2 * K + 1> predicted;
  predicted[0] = h(x);
  Vec<N> delta = Vec<N>::Zero();
  for (int i = 0; i < 2 * K; ++i) {
    delta.template head<K>() = offsets.col(i);
    predicted[i + 1] = h(Model::retract(x, delta));
  }
  Vec<M> z_mean = w.mean0 * predicted[0];
  for (int i = 1; i <= 2 * K; ++i) z_mean += w.other * predicted[i];
  out.covariance = R;
  Mat<K, M> cross_k = Mat<K, M>::Zero();
  for (int i = 0; i <= 2 * K; ++i) {
    const Vec<M> dz = predicted[i] - z_mean;
    const double weight = i == 0 ? w.cov0 : w.other;
    out.covariance.noalias() += weight * dz * dz.transpose();
    if (i > 0) cross_k.noalias() += weight * offsets.col(i - 1) * dz.transpose();
  }
  out.cross.template topRows<K>() = cross_k;
  out.cross.template bottomRows<N - K>().noalias() =
      P.template bottomLeftCorner<N - K, K>() * (P_kk.inverse() * cross_k);
  out.residual = z - z_mean;
  finishInnovation(out);
  return out;
}

// Applies an innovation: K = Pxz S⁻¹, x ← x ⊕ Kν, P ← P − K S Kᵀ.
template <class Model, int M>
void applyCorrection(typename Model::State& x, Mat<Model::kDim, Model::kDim>& P,
                     const Innovation<Model::kDim, M>& innovation) {
  x = Model::normalize(Model::retract(x, innovation.gain * innovation.residual));
  // K S Kᵀ = Pxz Kᵀ: symmetric up to rounding, which the next predict's symmetrize removes.
  P.noalias() -= innovation.cross * innovation.gain.transpose();
}

}  // namespace armtracker::ukf
