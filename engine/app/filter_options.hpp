#pragma once
// The filter options every command that runs a filter takes: --filter NAME and --params FILE.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "armtracker/filter/filter_factory.hpp"

namespace armtracker::cli {

struct FilterArgs {
  std::vector<std::string> names;  // each checked against filterNames() while parsing
  std::optional<std::string> params_file;
};

// kOne: --filter NAME once (default robust); kEach: --filter NAME, repeatable, the filters a
// benchmark compares (`each_default` when none is given).
enum class FilterCount { kOne, kEach };
void addFilterOptions(CLI::App& command, FilterArgs& args, FilterCount count,
                      const std::vector<std::string>& each_default = {});

// The one filter's name (kOne).
std::string filterName(const FilterArgs& args);
// The config with --params applied (throws UsageError for a file that cannot be used).
FilterConfig filterConfig(const FilterArgs& args);

}  // namespace armtracker::cli
