#pragma once
// Consistency of a filter's innovations: the normalised innovation squared (NIS) of a
// consistent filter with a k-dimensional measurement is χ²_k distributed (Bar-Shalom, Li &
// Kirubarajan, "Estimation with Applications to Tracking and Navigation", 2001, §5.4), so its
// mean is k and 95 % of the samples lie inside the two-sided 95 % band. A mean well above k
// says the filter believes itself more than it should (noise too small); well below, the noise
// is set too large and the filter ignores good measurements.
#include <cstddef>
#include <limits>
#include <span>

namespace armtracker::tuning {

// χ² cumulative distribution for k = 1, 2, 3 degrees of freedom (closed forms via erf and
// exp). x < 0 gives 0. Throws std::invalid_argument for another k.
double chiSquareCdf(int dof, double x);
// Its inverse, by bisection to 1e-12 relative. p in (0, 1); throws std::invalid_argument for a
// p outside it or a k outside 1..3.
double chiSquareQuantile(int dof, double p);

struct ChiSquareBand {
  double lower = 0.0;  // the 2.5 % quantile
  double upper = 0.0;  // the 97.5 % quantile
};
ChiSquareBand chiSquareBand95(int dof);

// What the consistency meter says.
enum class NisVerdict {
  kNoData,          // no finite NIS in the window
  kConsistent,      // mean NIS within [0.5 k, 2 k]
  kNoiseTooSmall,   // mean NIS > 2 k: raise the measurement (or process) noise
  kNoiseTooLarge,   // mean NIS < 0.5 k: lower it
};
const char* nisVerdictText(NisVerdict verdict);

struct NisWindowStats {
  std::size_t count = 0;           // finite samples used (NaN = the update did not run)
  double mean = 0.0;               // mean NIS
  double mean_over_dof = 0.0;      // mean / k; 1 for a consistent filter
  double fraction_inside = 0.0;    // share inside the 95 % band; 0.95 for a consistent filter
  ChiSquareBand band{};
  NisVerdict verdict = NisVerdict::kNoData;
};
// Over the finite values of `nis`. The factor-of-2 tolerance on the mean is deliberate: the
// innovations of a low-passed measurement are correlated from sample to sample, so the tight
// band of a mean of independent χ² samples would call every real filter inconsistent.
NisWindowStats nisWindowStats(std::span<const double> nis, int dof);

// The robust filter's two NIS (pipeline/tuning.hpp, FilterDiagnosticsSample): the gravity
// direction (its radial residual is second order) and the magnetometer heading.
constexpr int kAccelNisDof = 2;
constexpr int kMagNisDof = 1;

// The window of the consistency statistic: the samples of the last 10 s (by time stamp) before
// the newest. The live meter shows it over the pipeline's newest samples, and auto-tune and
// `tune --check` report it over the end of the run they evaluate, so the three agree. Long
// enough that a mean over it is steady (a few hundred updates at 100 Hz even with the heading
// gated half the time), short enough that a moved slider shows within seconds.
constexpr double kNisWindow_s = 10.0;

// One sample's NIS, NaN where that update did not run.
struct NisSample {
  double t_s = 0.0;
  double accel_nis = std::numeric_limits<double>::quiet_NaN();
  double mag_nis = std::numeric_limits<double>::quiet_NaN();
};

struct ConsistencyStats {
  NisWindowStats accel, mag;  // dof kAccelNisDof and kMagNisDof
  // The time span of the samples in the window, s; both 0 when it holds none.
  double from_t_s = 0.0, to_t_s = 0.0;
};
// The one statistic of the meter and of auto-tune's evaluation: nisWindowStats of each NIS over
// the samples (in time order) with t_s > newest t_s - window_s and t_s >= not_before_t_s (a
// fresh filter's first seconds, which its initial covariance sets, left out). window_s = ∞
// takes all of them.
ConsistencyStats consistencyStats(std::span<const NisSample> samples, double window_s = kNisWindow_s,
                                  double not_before_t_s = -std::numeric_limits<double>::infinity());

}  // namespace armtracker::tuning
