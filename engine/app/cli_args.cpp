#include "cli_args.hpp"

#include <algorithm>
#include <charconv>

namespace armtracker::cli {

Args::Args(const std::vector<std::string>& words, const std::vector<std::string>& value_options,
           const std::vector<std::string>& flag_options) {
  const auto known = [](const std::vector<std::string>& list, const std::string& w) {
    return std::find(list.begin(), list.end(), w) != list.end();
  };
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word == "--help" || word == "-h") {
      help_ = true;
    } else if (known(value_options, word)) {
      if (i + 1 >= words.size()) throw UsageError("option " + word + " needs a value");
      values_.emplace(word, words[++i]);
    } else if (known(flag_options, word)) {
      values_.emplace(word, "");
    } else if (word.size() > 1 && word[0] == '-') {
      throw UsageError("unknown option '" + word + "'");
    } else {
      positional_.push_back(word);
    }
  }
}

std::optional<std::string> Args::value(const std::string& option) const {
  const auto it = values_.find(option);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& option) const {
  const auto v = value(option);
  if (!v) throw UsageError("missing required option " + option);
  return *v;
}

std::vector<std::string> Args::values(const std::string& option) const {
  std::vector<std::string> out;
  const auto [first, last] = values_.equal_range(option);
  for (auto it = first; it != last; ++it) out.push_back(it->second);
  return out;
}

double Args::number(const std::string& option, double fallback) const {
  const auto v = value(option);
  if (!v) return fallback;
  double out = 0.0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc{} || ptr != v->data() + v->size()) {
    throw UsageError("option " + option + ": '" + *v + "' is not a number");
  }
  return out;
}

}  // namespace armtracker::cli
