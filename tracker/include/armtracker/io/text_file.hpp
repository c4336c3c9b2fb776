#pragma once
// Whole-file text I/O with the errors every writer and reader of the project reports.
#include <filesystem>
#include <string>
#include <string_view>

namespace armtracker::io {

// Throws std::runtime_error naming the file if it cannot be read.
std::string readTextFile(const std::filesystem::path& file);

// Replaces the file's contents; throws std::runtime_error "cannot open for writing 'FILE':
// reason" or "cannot write 'FILE': reason" (checked after close, where a full disk shows).
void writeTextFile(const std::filesystem::path& file, std::string_view text);
// The same through FILE.tmp-PID in the same folder, renamed over the file once written whole:
// a failure (full disk, a kill) leaves the old file or none, never half a new one. The
// temporary is removed on failure; errors as writeTextFile's, or "cannot rename 'TMP' to
// 'FILE': reason".
void writeTextFileAtomically(const std::filesystem::path& file, std::string_view text);

// Appends a number as CSV text, independent of the locale: the shortest text that reads back
// exactly (significant_digits = 0), or %.Ng; NaN as "nan" (to_chars would write "-nan" for a
// NaN with its sign bit set, and unknown is just unknown).
void appendCsvNumber(std::string& out, double value, int significant_digits = 0);

}  // namespace armtracker::io
