#include "armtracker/io/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <system_error>

namespace armtracker::io {

namespace {

std::string formatWhat(const std::string& file, std::size_t line, std::size_t column_number,
                       const std::string& column_name, const std::string& problem,
                       const std::string& expected) {
  std::string what = file;
  if (line > 0) {
    what += ':' + std::to_string(line);
    if (column_number > 0) what += ':' + std::to_string(column_number);
  }
  if (!column_name.empty()) what += " (column '" + column_name + "')";
  what += ": " + problem;
  if (!expected.empty()) what += ", expected " + expected;
  return what;
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  std::size_t begin = 0;
  std::size_t end = s.size();
  while (begin < end && isBlank(s[begin])) ++begin;
  while (end > begin && isBlank(s[end - 1])) --end;
  return s.substr(begin, end - begin);
}

// A field as quoted in an error: long text is cut so that one bad cell cannot flood a log.
std::string quoted(std::string_view field) {
  constexpr std::size_t kMaxShown = 40;
  if (field.size() <= kMaxShown) return "'" + std::string(field) + "'";
  return "'" + std::string(field.substr(0, kMaxShown)) + "...'";
}

std::string joinNames(std::span<const std::string_view> names) {
  std::string joined;
  for (std::string_view name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name.empty() ? std::string("''") : name;
  }
  return joined;
}

// Walks the text line by line, giving each line's 1-based number and its content without
// the line end ('\r' removed too).
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {
    // A UTF-8 byte-order mark, as spreadsheet exports write it.
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") p_ += 3;
  }

  bool next(std::string_view& line) {
    if (p_ == end_) return false;
    const char* newline = static_cast<const char*>(std::memchr(p_, '\n', end_ - p_));
    const char* line_end = newline != nullptr ? newline : end_;
    const char* content_end = line_end;
    if (content_end > p_ && content_end[-1] == '\r') --content_end;
    line = std::string_view(p_, content_end - p_);
    p_ = newline != nullptr ? newline + 1 : end_;
    ++line_number_;
    return true;
  }

  std::size_t lineNumber() const { return line_number_; }

 private:
  const char* p_;
  const char* end_;
  std::size_t line_number_ = 0;
};

// Comment ('#' after optional blanks) or blank line.
bool isSkipped(std::string_view line) {
  for (char c : line) {
    if (isBlank(c)) continue;
    return c == '#';
  }
  return true;
}

// Parses one trimmed field; false if it is not entirely a number.
bool parseNumber(const char* begin, const char* end, double& value) {
  // from_chars takes no leading '+', strtod does; accept it, but not "+-1" or "++1".
  if (begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+') {
    ++begin;
  }
  if (begin == end) return false;
  const std::from_chars_result result = std::from_chars(begin, end, value);
  if (result.ptr != end) return false;
  if (result.ec == std::errc{}) return true;
  if (result.ec != std::errc::result_out_of_range) return false;
  // Out of range: an underflow is a value that rounds to 0 (or a subnormal), which strtod
  // gives; an overflow is not a reading anyone meant. The copy is rare, so it may be slow.
  const std::string copy(begin, end);
  errno = 0;
  const double strtod_value = std::strtod(copy.c_str(), nullptr);
  if (!std::isfinite(strtod_value)) return false;
  value = strtod_value;
  return true;
}

std::vector<std::string_view> splitHeader(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

constexpr int kNotRequested = -1;

}  // namespace

CsvError::CsvError(std::string file, std::size_t line, std::size_t column_number,
                   std::string column_name, std::string problem, std::string expected)
    : std::runtime_error(formatWhat(file, line, column_number, column_name, problem, expected)),
      file_(std::move(file)),
      line_(line),
      column_number_(column_number),
      column_name_(std::move(column_name)),
      problem_(std::move(problem)),
      expected_(std::move(expected)) {}

std::optional<std::size_t> CsvColumns::indexOf(std::string_view name) const noexcept {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return k;
  }
  return std::nullopt;
}

const std::vector<double>* CsvColumns::find(std::string_view name) const noexcept {
  const std::optional<std::size_t> k = indexOf(name);
  return k ? &values[*k] : nullptr;
}

CsvError CsvColumns::cellError(std::size_t column, std::size_t row, std::string problem,
                               std::string expected) const {
  return CsvError(source, line_numbers.at(row), field_numbers.at(column), names.at(column),
                  std::move(problem), std::move(expected));
}

CsvColumns parseCsvColumns(std::string_view text, std::string_view display_name,
                           std::span<const std::string_view> required,
                           std::span<const std::string_view> optional) {
  // Programmer errors: the caller's list of names, not the file.
  std::vector<std::string_view> requested(required.begin(), required.end());
  requested.insert(requested.end(), optional.begin(), optional.end());
  for (std::size_t i = 0; i < requested.size(); ++i) {
    for (std::size_t j = i + 1; j < requested.size(); ++j) {
      if (requested[i] == requested[j]) {
        throw std::invalid_argument("readCsvColumns: column '" + std::string(requested[i]) +
                                    "' requested twice");
      }
    }
  }

  CsvColumns table;
  table.source = std::string(display_name);
  LineCursor cursor(text);
  std::string_view line;

  // Header: the first line that is neither blank nor a comment.
  bool has_header = false;
  while (cursor.next(line)) {
    if (!isSkipped(line)) {
      has_header = true;
      break;
    }
  }
  if (!has_header) {
    throw CsvError(table.source, 0, 0, "", "no header line (the file is empty or all comments)",
                   "a header naming the columns " + joinNames(required));
  }
  table.header_line = cursor.lineNumber();
  const std::vector<std::string_view> header = splitHeader(line);
  const std::size_t field_count = header.size();
  std::vector<std::string> header_names(header.begin(), header.end());

  // Where each requested column sits; a requested name must not appear twice.
  std::vector<int> slot_of_field(field_count, kNotRequested);
  std::vector<std::string_view> missing_required;
  for (std::size_t r = 0; r < requested.size(); ++r) {
    const std::string_view name = requested[r];
    std::size_t found_at = field_count;
    for (std::size_t f = 0; f < field_count; ++f) {
      if (header[f] != name) continue;
      if (found_at != field_count) {
        throw CsvError(table.source, table.header_line, f + 1, std::string(name),
                       "column name appears twice in the header (fields " +
                           std::to_string(found_at + 1) + " and " + std::to_string(f + 1) + ")",
                       "each column once");
      }
      found_at = f;
    }
    if (found_at == field_count) {
      if (r < required.size()) missing_required.push_back(name);
      continue;
    }
    slot_of_field[found_at] = static_cast<int>(table.names.size());
    table.names.emplace_back(name);
    table.field_numbers.push_back(found_at + 1);
  }
  if (!missing_required.empty()) {
    std::string missing;
    for (std::string_view name : missing_required) {
      missing += (missing.empty() ? "'" : ", '") + std::string(name) + "'";
    }
    throw CsvError(table.source, table.header_line, 0, std::string(missing_required.front()),
                   "header lacks required column" + std::string(missing_required.size() > 1 ? "s " : " ") +
                       missing + " (found: " + joinNames(header_names) + ")",
                   "the columns " + joinNames(required));
  }

  // Reserve for the worst case of one row per remaining line; counting newlines is far
  // cheaper than the reallocations it saves.
  const std::size_t line_estimate =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  table.values.resize(table.names.size());
  for (std::vector<double>& column : table.values) column.reserve(line_estimate);
  table.line_numbers.reserve(line_estimate);

  const std::string expected_fields =
      std::to_string(field_count) + " fields as in the header on line " + std::to_string(table.header_line);

  while (cursor.next(line)) {
    if (isSkipped(line)) continue;
    const char* p = line.data();
    const char* const line_end = p + line.size();
    std::size_t field = 0;
    while (true) {
      const char* field_end = p;
      while (field_end != line_end && *field_end != ',') ++field_end;
      if (field < field_count && slot_of_field[field] != kNotRequested) {
        const char* begin = p;
        const char* end = field_end;
        while (begin != end && isBlank(*begin)) ++begin;
        while (end != begin && isBlank(end[-1])) --end;
        double value = 0.0;
        if (!parseNumber(begin, end, value)) {
          const std::string_view seen(begin, static_cast<std::size_t>(end - begin));
          throw CsvError(table.source, cursor.lineNumber(), field + 1, header_names[field],
                         seen.empty() ? std::string("empty field")
                                      : quoted(seen) + " is not a number",
                         "a decimal number (such as -1.5e-3, nan or inf)");
        }
        table.values[static_cast<std::size_t>(slot_of_field[field])].push_back(value);
      }
      ++field;
      if (field_end == line_end) break;
      p = field_end + 1;
    }
    if (field < field_count) {
      throw CsvError(table.source, cursor.lineNumber(), field + 1, header_names[field],
                     "line ends after " + std::to_string(field) + " field" + (field == 1 ? "" : "s"),
                     expected_fields);
    }
    if (field > field_count) {
      throw CsvError(table.source, cursor.lineNumber(), field_count + 1, "",
                     "line has " + std::to_string(field) + " fields", expected_fields);
    }
    table.line_numbers.push_back(cursor.lineNumber());
  }
  return table;
}

std::string readCsvText(const std::filesystem::path& file) {
  const std::string display_name = file.string();
  // One read of the whole file: the recordings are a few MB, and parsing from memory is
  // what makes the reader fast.
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(std::fopen(display_name.c_str(), "rb"),
                                                         &std::fclose);
  const auto fail = [&](const char* what) {
    const int error_number = errno;
    std::string problem = what;
    if (error_number != 0) problem += std::string(" (") + std::strerror(error_number) + ")";
    return CsvError(display_name, 0, 0, "", problem, "a readable CSV file");
  };
  if (!stream) throw fail("cannot open file");
  std::error_code size_error;
  if (std::filesystem::is_directory(file, size_error)) {
    throw CsvError(display_name, 0, 0, "", "is a directory", "a readable CSV file");
  }
  std::string text;
  char buffer[1 << 16];
  // Size hint only: the loop reads until end of file, so a file that grows or a pipe works.
  const std::uintmax_t size_hint = std::filesystem::file_size(file, size_error);
  if (!size_error) text.reserve(static_cast<std::size_t>(size_hint));
  while (true) {
    const std::size_t read = std::fread(buffer, 1, sizeof buffer, stream.get());
    text.append(buffer, read);
    if (read < sizeof buffer) break;
  }
  if (std::ferror(stream.get()) != 0) throw fail("cannot read file");
  return text;
}

CsvColumns readCsvColumns(const std::filesystem::path& file,
                          std::span<const std::string_view> required,
                          std::span<const std::string_view> optional) {
  return parseCsvColumns(readCsvText(file), file.string(), required, optional);
}

}  // namespace armtracker::io
