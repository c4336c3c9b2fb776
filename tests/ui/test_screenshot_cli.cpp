// `armtracker screenshot --panels` end to end: the real executable renders the arm with the
// panels docked beside the view, and the view is exactly the screenshot of its size.
#include <doctest/doctest.h>
#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "armtracker/ui/panels.hpp"

namespace armtracker {

namespace {

std::filesystem::path modelFile() {
  if (const char* file = std::getenv("ARMTRACKER_MODEL"); file && *file) return file;
  const std::filesystem::path source = std::filesystem::path(ARMTRACKER_SOURCE_DIR) / "assets" / "models" / "human.glb";
  return std::filesystem::exists(source) ? source : std::filesystem::path{};
}

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Png readPng(const std::filesystem::path& file) {
  Png png;
  int channels = 0;
  unsigned char* data = stbi_load(file.c_str(), &png.width, &png.height, &channels, 4);
  REQUIRE_MESSAGE(data != nullptr, file << ": " << stbi_failure_reason());
  png.rgba.assign(data, data + static_cast<std::size_t>(png.width) * png.height * 4);
  stbi_image_free(data);
  return png;
}

}  // namespace

TEST_CASE("screenshot --panels docks the panels beside the view: the view is the plain screenshot of the narrower size") {
  const std::filesystem::path model = modelFile();
  if (model.empty()) {
    MESSAGE("skipped: no human model (assets/models/human.glb is made by `armtracker make-model`; or set ARMTRACKER_MODEL)");
    return;
  }
  const std::filesystem::path dir = std::filesystem::path(ARMTRACKER_BINARY_DIR) / "ui-test-screenshots";
  std::filesystem::create_directories(dir);
  const ui::PanelRect rect = ui::panelRect(800, 450);
  const int view_width = static_cast<int>(rect.x);
  REQUIRE(view_width == 480);  // 320 px of panels
  const std::string base = std::string(ARMTRACKER_EXE) + " screenshot --quat 1,0,0,0 --elbow 20 --model '" + model.string() +
                           "' --out ";
  REQUIRE(std::system((base + "'" + (dir / "view.png").string() + "' --size 480x450 2>/dev/null").c_str()) == 0);
  REQUIRE(std::system((base + "'" + (dir / "panels.png").string() + "' --size 800x450 --panels 2>/dev/null").c_str()) == 0);
  const Png view = readPng(dir / "view.png"), panels = readPng(dir / "panels.png");
  REQUIRE(view.width == view_width);
  REQUIRE(panels.width == 800);
  std::size_t view_changed = 0, column = 0, column_dark = 0;
  for (int y = 0; y < 450; ++y) {
    for (int x = 0; x < 800; ++x) {
      const unsigned char* p = &panels.rgba[(static_cast<std::size_t>(y) * 800 + x) * 4];
      if (x < view_width) {
        const unsigned char* v = &view.rgba[(static_cast<std::size_t>(y) * view_width + x) * 4];
        view_changed += p[0] != v[0] || p[1] != v[1] || p[2] != v[2];
      } else {
        ++column;
        column_dark += p[0] < 40 && p[1] < 40 && p[2] < 40;  // the opaque dark background, or text on it
      }
    }
  }
  // The scene renders identically twice (llvmpipe is deterministic): the docked view is the
  // narrower screenshot pixel for pixel, nothing of the panels leaks into it, and the column
  // is the panels' own opaque background (the figure never shows through it).
  CHECK(view_changed == 0);
  CHECK(static_cast<double>(column_dark) > 0.6 * static_cast<double>(column));
}

}  // namespace armtracker
