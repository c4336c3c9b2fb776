#include "armtracker/filter/filter_factory.hpp"

#include <stdexcept>

namespace armtracker {

std::vector<std::string> filterNames() { return {"robust", "paper", "madgwick"}; }

std::unique_ptr<OrientationFilter> makeFilter(std::string_view name, const FilterConfig& config) {
  if (name == "robust") return std::make_unique<RobustUkf>(config.robust);
  if (name == "paper") return std::make_unique<PaperUkf>(config.paper);
  if (name == "madgwick") return std::make_unique<MadgwickFilter>(config.madgwick);
  std::string known;
  for (const auto& n : filterNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown filter '" + std::string(name) + "', expected one of: " + known);
}

bool filterKeepsCovariance(std::string_view name) { return name == "robust" || name == "paper"; }

}  // namespace armtracker
