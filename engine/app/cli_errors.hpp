#pragma once
// The errors a subcommand throws for main() to report (docs/conventions.md, "Errors").
#include <stdexcept>

namespace armtracker::cli {

// A mistake in the command line that the parser cannot see (options that go together, a value
// out of range for another option's choice): main() reports it as it reports CLI11's own parse
// errors, naming the command and where its options are listed; exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An input file that cannot be used as it is (a recording with no still T-pose): main() prints
// the message, which names the file and the reason, without pointing at the options; exit 2.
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

}  // namespace armtracker::cli
