#pragma once
// A small, strict command-line parser shared by the subcommands: `--name value` and
// `--flag` options, positional arguments, and a usage error that names the offending word.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace armtracker::cli {

// A mistake in the command line: main() prints it with the subcommand's usage, exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An input file that cannot be used as it is (a recording with no still T-pose): main() prints
// the message, which names the file and the reason, without the usage; exit 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs f, turning a library's std::invalid_argument (a bad name or value) into a UsageError.
template <class F>
auto asUsage(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

class Args {
 public:
  // `value_options` take a value (`--out FILE`); `flag_options` do not. Anything else that
  // starts with "--" is an error.
  Args(const std::vector<std::string>& words, const std::vector<std::string>& value_options,
       const std::vector<std::string>& flag_options);

  bool has(const std::string& option) const { return values_.count(option) > 0; }
  bool helpRequested() const { return help_; }
  std::optional<std::string> value(const std::string& option) const;
  std::string required(const std::string& option) const;
  // All values of a repeatable option, in order.
  std::vector<std::string> values(const std::string& option) const;
  double number(const std::string& option, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace armtracker::cli
