#include "armtracker/tuning/nis.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace armtracker::tuning {

namespace {

void requireDof(int dof) {
  if (dof < 1 || dof > 3) throw std::invalid_argument("NIS degrees of freedom = " + std::to_string(dof) + ", expected 1..3");
}

}  // namespace

double chiSquareCdf(int dof, double x) {
  requireDof(dof);
  if (!(x > 0.0)) return 0.0;
  switch (dof) {
    case 1: return std::erf(std::sqrt(x / 2.0));
    case 2: return 1.0 - std::exp(-x / 2.0);
    default: return std::erf(std::sqrt(x / 2.0)) - std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0);
  }
}

double chiSquareQuantile(int dof, double p) {
  requireDof(dof);
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("χ² quantile: p = " + std::to_string(p) + ", expected (0, 1)");
  double lo = 0.0, hi = 1.0;
  while (chiSquareCdf(dof, hi) < p) hi *= 2.0;  // the CDF is increasing; p < 1 ends this
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquareCdf(dof, mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ChiSquareBand chiSquareBand95(int dof) { return {chiSquareQuantile(dof, 0.025), chiSquareQuantile(dof, 0.975)}; }

const char* nisVerdictText(NisVerdict verdict) {
  switch (verdict) {
    case NisVerdict::kNoData: return "no data";
    case NisVerdict::kConsistent: return "consistent";
    case NisVerdict::kNoiseTooSmall: return "noise too small (filter overconfident)";
    case NisVerdict::kNoiseTooLarge: return "noise too large (filter underconfident)";
  }
  return "?";
}

NisWindowStats nisWindowStats(std::span<const double> nis, int dof) {
  NisWindowStats s;
  s.band = chiSquareBand95(dof);
  std::size_t inside = 0;
  double sum = 0.0;
  for (double v : nis) {
    if (!std::isfinite(v)) continue;
    ++s.count;
    sum += v;
    if (v >= s.band.lower && v <= s.band.upper) ++inside;
  }
  if (s.count == 0) return s;
  s.mean = sum / static_cast<double>(s.count);
  s.mean_over_dof = s.mean / dof;
  s.fraction_inside = static_cast<double>(inside) / static_cast<double>(s.count);
  s.verdict = s.mean_over_dof > 2.0   ? NisVerdict::kNoiseTooSmall
              : s.mean_over_dof < 0.5 ? NisVerdict::kNoiseTooLarge
                                      : NisVerdict::kConsistent;
  return s;
}

ConsistencyStats consistencyStats(std::span<const NisSample> samples, double window_s, double not_before_t_s) {
  ConsistencyStats s;
  std::size_t first = samples.size();
  if (!samples.empty()) {
    const double from_t_s = samples.back().t_s - window_s;
    first = 0;
    while (first < samples.size() && (samples[first].t_s <= from_t_s || samples[first].t_s < not_before_t_s)) ++first;
  }
  std::vector<double> accel, mag;
  accel.reserve(samples.size() - first);
  mag.reserve(samples.size() - first);
  for (std::size_t i = first; i < samples.size(); ++i) {
    accel.push_back(samples[i].accel_nis);
    mag.push_back(samples[i].mag_nis);
  }
  s.accel = nisWindowStats(accel, kAccelNisDof);
  s.mag = nisWindowStats(mag, kMagNisDof);
  if (first < samples.size()) {
    s.from_t_s = samples[first].t_s;
    s.to_t_s = samples.back().t_s;
  }
  return s;
}

}  // namespace armtracker::tuning
