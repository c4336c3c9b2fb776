#pragma once
// The filters' parameter files (`track --params FILE`, docs/filters-and-results.md): the
// FilterConfig of filter/filter_factory.hpp as `section.field = value` lines.
#include <filesystem>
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

}  // namespace armtracker::io
