#pragma once
// Filters by name, with their parameters from one config: what the command line, the
// benchmarks and the live pipeline use.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "armtracker/filter/madgwick.hpp"
#include "armtracker/filter/orientation_filter.hpp"
#include "armtracker/filter/paper_ukf.hpp"
#include "armtracker/filter/robust_ukf.hpp"

namespace armtracker {

// Every filter's params. The default filter is "robust".
struct FilterConfig {
  PaperUkfParams paper{};
  RobustUkfParams robust{};
  MadgwickParams madgwick{};
  void setInitMode(InitMode mode) {
    paper.init_mode = mode;
    robust.init_mode = mode;
  }
  // As the arm tracker runs its filter: in ENU (kAccMag), with G fixed from the output at the
  // T-pose, so the world must keep the heading it had then (HeadingReference::kInitialHeading).
  void setForTracking() {
    setInitMode(InitMode::kAccMag);
    robust.heading_reference = RobustUkfParams::HeadingReference::kInitialHeading;
  }
};

inline constexpr std::string_view kDefaultFilterName = "robust";

// "robust", "paper", "madgwick".
std::vector<std::string> filterNames();

// Throws std::invalid_argument listing the known names for an unknown one.
std::unique_ptr<OrientationFilter> makeFilter(std::string_view name, const FilterConfig& config);

// Whether makeFilter(name) keeps an attitude covariance (attitudeCovariance() set once it is
// initialised): the UKFs do, Madgwick's filter does not. Known before any sample, so a command
// that needs one can refuse at once. False for an unknown name.
bool filterKeepsCovariance(std::string_view name);

}  // namespace armtracker
