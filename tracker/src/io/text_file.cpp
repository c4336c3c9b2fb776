#include "armtracker/io/text_file.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace armtracker::io {

std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeTextFile(const std::filesystem::path& file, std::string_view text) {
  errno = 0;
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  const auto fail = [&](const char* what) {
    std::string message = "cannot " + std::string(what) + " '" + file.string() + "'";
    if (errno != 0) message += std::string(": ") + std::strerror(errno);
    return std::runtime_error(message);
  };
  if (!stream) throw fail("open for writing");
  stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  // Errors such as a full disk show only when the buffer is flushed, at close.
  stream.close();
  if (!stream) throw fail("write");
}

void writeTextFileAtomically(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid());
  try {
    writeTextFile(temporary, text);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + file.string() + "': " + error.message());
  }
}

void appendCsvNumber(std::string& out, double value, int significant_digits) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char field[64];
  const auto written = significant_digits > 0
                           ? std::to_chars(field, field + sizeof field, value, std::chars_format::general, significant_digits)
                           : std::to_chars(field, field + sizeof field, value);
  out.append(field, written.ptr);
}

}  // namespace armtracker::io
