#include "filter_options.hpp"

#include <stdexcept>

namespace armtracker::cli {

FilterConfig filterConfigFromArgs(const Args& args) {
  FilterConfig config;
  if (const auto file = args.value("--params")) {
    try {
      loadFilterParams(*file, config);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  return config;
}

std::string filterNameFromArgs(const Args& args) {
  const std::string name = args.value("--filter").value_or(std::string(kDefaultFilterName));
  for (const auto& known : filterNames()) {
    if (known == name) return name;
  }
  std::string list;
  for (const auto& known : filterNames()) list += (list.empty() ? "" : ", ") + known;
  throw UsageError("--filter: unknown filter '" + name + "', expected one of: " + list);
}

}  // namespace armtracker::cli
