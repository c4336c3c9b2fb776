#include "filter_options.hpp"

#include <stdexcept>

#include "armtracker/io/filter_params_io.hpp"
#include "cli_errors.hpp"

namespace armtracker::cli {

namespace {

std::string commaList(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

void addFilterOptions(CLI::App& command, FilterArgs& args, FilterCount count, const std::vector<std::string>& each_default) {
  const std::string names = commaList(filterNames());
  const CLI::Validator known_filter(
      [names](std::string& name) {
        for (const auto& known : filterNames()) {
          if (known == name) return std::string();
        }
        return "unknown filter '" + name + "', expected one of: " + names;
      },
      "");
  CLI::Option* filter =
      count == FilterCount::kOne
          ? command.add_option("--filter", args.names, "the orientation filter: " + names + " (default " +
                                                           std::string(kDefaultFilterName) + ")")
                ->expected(1)
          : command.add_option("--filter", args.names, "a filter to run, repeatable: " + names + " (default " + commaList(each_default) + ")")
                ->allow_extra_args(false);
  filter->type_name("NAME")->check(known_filter);
  command.add_option("--params", args.params_file,
                     "filter parameters, 'section.field = value' lines (docs/filters-and-results.md)")
      ->type_name("FILE");
}

std::string filterName(const FilterArgs& args) {
  return args.names.empty() ? std::string(kDefaultFilterName) : args.names.front();
}

FilterConfig filterConfig(const FilterArgs& args) {
  FilterConfig config;
  if (args.params_file) {
    try {
      io::loadFilterParams(*args.params_file, config);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
  }
  return config;
}

}  // namespace armtracker::cli
