#pragma once
// Filters by name, with their parameters from one config: what the command line, the
// benchmarks and the live pipeline use.
#include <filesystem>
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

// Reads `section.field = value` lines (# comments, blank lines allowed) into config, e.g.
//   robust.mag_heading_noise_rad = 0.1
//   paper.unscented.alpha = 0.001
// Throws std::runtime_error "FILE:LINE: ..." naming an unknown key or a bad value; the
// params are validated afterwards as a whole.
void loadFilterParams(const std::filesystem::path& file, FilterConfig& config);
void parseFilterParams(std::string_view text, std::string_view display_name, FilterConfig& config);

}  // namespace armtracker
