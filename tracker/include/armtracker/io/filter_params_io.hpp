#pragma once
// The filters' parameter files (`track --params FILE`, docs/filters-and-results.md): the
// FilterConfig of filter/filter_factory.hpp as `section.field = value` lines.
#include <filesystem>
#include <string>
#include <string_view>

#include "armtracker/filter/filter_factory.hpp"

namespace armtracker::io {

// Reads `section.field = value` lines (# comments, blank lines allowed) into config, e.g.
//   robust.mag_heading_noise_rad = 0.1
//   paper.unscented.alpha = 0.001
// Throws std::runtime_error "FILE:LINE: ..." naming an unknown key or a bad value; the
// params are validated afterwards as a whole.
void loadFilterParams(const std::filesystem::path& file, FilterConfig& config);
void parseFilterParams(std::string_view text, std::string_view display_name, FilterConfig& config);

// The writer of the same format (`tune --out`): every field of the config, one line each in key
// order, each value the shortest text that reads back exactly, so parseFilterParams gives the
// config back bit for bit. `comment` (may hold several lines) goes first, each line after "# ".
std::string formatFilterParams(const FilterConfig& config, std::string_view comment = {});
// Writes formatFilterParams to a temporary file beside `file`, renamed over it when complete,
// so `file` is either the old one or the whole new one; throws std::runtime_error naming the
// file and the reason.
void writeFilterParams(const std::filesystem::path& file, const FilterConfig& config, std::string_view comment = {});

}  // namespace armtracker::io
