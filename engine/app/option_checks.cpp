#include "option_checks.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

namespace armtracker::cli {

CLI::Validator isNumber() {
  // No description: the option's value name (M, HZ, S) says what it takes in the help.
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool number = error == std::errc{} && end == text.data() + text.size();
        return number ? std::string() : "'" + text + "' is not a number";
      },
      "");
}

CLI::Validator oneOf(std::vector<std::string> names) {
  return CLI::Validator(
      [names = std::move(names)](std::string& text) {
        const bool known = std::find(names.begin(), names.end(), text) != names.end();
        return known ? std::string() : "'" + text + "', expected " + orList(names);
      },
      "");
}

std::string orList(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ");
    list += names[i];
  }
  return list;
}

}  // namespace armtracker::cli
