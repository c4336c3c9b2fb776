#pragma once
// The checks CLI11 runs on option values while it parses, worded as the project's usage errors:
// CLI11 puts the option's name in front ("--side: 'up', expected right or left").
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace armtracker::cli {

// The whole word is a number (std::from_chars): "'abc' is not a number".
CLI::Validator isNumber();

// The word is one of `names`: "'up', expected right or left".
CLI::Validator oneOf(std::vector<std::string> names);

// "a", "a or b", "a, b or c".
std::string orList(const std::vector<std::string>& names);

// --name VALUE, a number checked by isNumber before CLI11 converts it; `value` keeps its
// initial value when the option is absent (a std::optional stays empty).
template <class T>
CLI::Option* addNumber(CLI::App& command, const std::string& name, T& value, const std::string& value_name,
                       const std::string& help) {
  return command.add_option(name, value, help)->type_name(value_name)->check(isNumber());
}

}  // namespace armtracker::cli
